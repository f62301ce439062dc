<?xml version="1.0"?>
<!-- A recorded run (benchmark.launch record:=true) played back into the viz node and RViz:
     roslaunch launch/replay.launch bag:=/tmp/glocal_glocal_3_1.bag mission:=problem_3
     Topics are listed in both spellings: record:=true stores them by relative name (world_state),
     and rosbag play matches names exactly. The bag's own /clock (the run's simulated time) is left out: the clock rosbag play publishes
     itself is the only one, so RViz never sees time jump. The viz node keeps drawing the last state when
     the bag ends. -->
<launch>
  <arg name="bag" doc="a bag recorded with benchmark.launch record:=true"/>
  <arg name="mission" default="problem_3" doc="the mission the bag ran: a name under config/missions/ or a path"/>
  <arg name="playback_rate" default="1.0" doc="rosbag play's rate factor (e.g. 0.2 to slow a fast run down)"/>
  <arg name="start" default="0" doc="seconds into the bag to start from"/>
  <arg name="rviz" default="true" doc="open RViz (config/glocal.rviz); false: only the viz node (topic markers)"/>
  <arg name="rviz_config" default="$(find glocal_bringup)/config/glocal.rviz" doc="RViz's configuration file"/>
  <arg name="agents" default="10" doc="agents of the run (their routes agent_i/route are played)"/>

  <arg name="config" value="$(find glocal_bringup)/config"/>
  <arg name="mission_file" value="$(eval arg('mission') if ('/' in arg('mission') or arg('mission').endswith('.yaml')) else arg('config') + '/missions/' + arg('mission') + '.yaml')"/>
  <arg name="bag_file" value="$(eval arg('bag') if arg('bag').startswith('/') else env('PWD') + '/' + arg('bag'))"/>

  <!-- The map, the robots' tf poses and their routes, in both spellings too. -->
  <arg name="outputs" value="$(eval 'map /map tf /tf ' + ' '.join('agent_%d/route /agent_%d/route' % (i, i) for i in range(int(arg('agents')))))"/>
  <param name="/use_sim_time" value="true"/>
  <param name="mission_file" value="$(arg mission_file)"/>
  <rosparam command="load" file="$(arg config)/viz.yaml" ns="viz"/>
  <node pkg="rosbag" type="play" name="play" required="false" output="screen"
        args="--clock -r $(arg playback_rate) -s $(arg start) $(arg bag_file) --topics world_state /world_state help_request /help_request willingness_reply /willingness_reply task_allocation /task_allocation failure /failure plan /plan tick /tick mission_result /mission_result $(arg outputs)"/>
  <node pkg="glocal_viz" type="viz_node" name="viz" output="screen"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(arg rviz_config)"/>
</launch>
