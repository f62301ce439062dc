<?xml version="1.0"?>
<!-- The fleet stand-in alone (docs/robots.md): move_base, tf and odometry for every robot of a
     mission on a grid map, in wall time.
     roslaunch glocal_bringup fleet_sim.launch mission:=warehouse faults:='["agent_3:abort@5"]' -->
<launch>
  <arg name="mission" default="warehouse" doc="a name under config/missions/ or a path to a mission YAML"/>
  <arg name="faults" default="[]" doc="injected faults, a YAML list of &quot;ROBOT:stop|abort|freeze@SECONDS&quot;"/>
  <arg name="time_scale" default="1" doc="simulated seconds per wall second: speeds and fault times run this much faster"/>
  <arg name="config" value="$(find glocal_bringup)/config"/>
  <arg name="mission_file" value="$(eval arg('mission') if ('/' in arg('mission') or arg('mission').endswith('.yaml')) else arg('config') + '/missions/' + arg('mission') + '.yaml')"/>
  <param name="mission_file" value="$(arg mission_file)"/>
  <param name="time_scale" type="double" value="$(arg time_scale)"/>
  <rosparam command="load" file="$(arg config)/fleet.yaml" ns="fleet"/>
  <rosparam param="fleet/faults" subst_value="true">$(arg faults)</rosparam>
  <node pkg="glocal_fleet" type="fleet_sim_node" name="fleet_sim" output="screen" required="true"/>
</launch>
