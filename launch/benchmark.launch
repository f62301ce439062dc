<?xml version="1.0"?>
<!-- One GLocal benchmark mission: planner, clock, environment and one agent node per robot.
     Ends by itself when the mission ends (mission_end is the required node).
     roslaunch launch/benchmark.launch mission:=problem_3 approach:=glocal failures:=3 seed:=1 \
               record:=true result:=/tmp/r.yaml -->
<launch>
  <arg name="mission" default="problem_3"
       doc="mission: a name under config/missions/ (problem_1|2|3) or a path to a mission YAML"/>
  <arg name="approach" default="glocal" doc="glocal (negotiate first, planner as fallback) | planner (re-plan on every failure) | agents (the agents allocate and repair everything themselves) | adaptive (agent/replan_strategy decides per failure)"/>
  <arg name="failures" default="0" doc="agent failures to inject, 0-3 in the paper"/>
  <arg name="failure_kind" default="" doc="full (the agent breaks) | partial (it loses one capability) | mixed; empty = environment/failure_kind of the config (full)"/>
  <arg name="replan_ticks" default="" doc="ticks a re-plan costs in the deterministic model (>= 2); empty = replan_ticks of the config (5)"/>
  <arg name="seed" default="1" doc="run seed: failure times and victims, and the planner's RNG"/>
  <arg name="agents" default="10" doc="number of agents in the mission (one agent node each)"/>
  <arg name="record" default="false" doc="record every glocal topic and /clock into a rosbag"/>
  <arg name="bag" default="/tmp/glocal_$(arg approach)_$(arg failures)_$(arg seed).bag" doc="bag file when record:=true"/>
  <arg name="result" default="" doc="result YAML file written at the end (docs/file-formats.md, Result); empty = none"/>
  <arg name="params" default="" doc="overlay parameter YAML (same layout as the config/ files, keys by namespace)"/>
  <arg name="output" default="log" doc="output of the agent, planner and clock nodes: log | screen"/>
  <arg name="required" default="true" doc="end the launch when the mission ends (false lets a rostest checker finish)"/>
  <arg name="rviz" default="false" doc="open RViz (config/glocal.rviz) on the viz node's markers (docs/running.md, &quot;Watching a mission&quot;"/>
  <arg name="viz" default="$(arg rviz)" doc="run the viz node (topic markers) even without RViz"/>
  <arg name="rate" default="" doc="at most this many ticks per wall second (clock/max_rate_hz), e.g. 10 to watch a run in RViz; empty = clock/max_rate_hz of the config (no limit)"/>
  <arg name="time" default="" doc="lockstep (ticks wait for every negotiation and re-plan: the paper, deterministic) | wall (a tick every tick_s / time_scale wall seconds; sets replan_model realtime and ROS wall time); empty = time of config/system.yaml (lockstep)"/>
  <arg name="time_scale" default="" doc="with time:=wall, simulated seconds per wall second (1 on real robots); empty = time_scale of the config (1)"/>
  <arg name="motion" default="" doc="simulated (each agent moves its robot) | navigation (each agent drives its robot through actionlib move_base and takes its pose from tf; needs time:=wall); empty = motion of config/system.yaml (simulated)"/>
  <arg name="fleet" default="$(eval arg('motion') == 'navigation')" doc="start the fleet stand-in (glocal_fleet, docs/robots.md) serving move_base for every robot; false for real robots"/>
  <arg name="fleet_faults" default="[]" doc="with fleet: faults to inject, a YAML list of &quot;ROBOT:stop|abort|freeze@SECONDS&quot; (config/fleet.yaml)"/>
  <arg name="observers" default="" doc="listening nodes the clock waits for (READY) before tick 0, e.g. [mission_checker]; empty = clock/observers"/>
  <arg name="nodelets" default="false" doc="true: every agent a nodelet in one process (agents_node: no serialization between agents, one start-up; a crash of it takes every agent down, each then a crash the mission repairs: docs/scale.md, &quot;Agents as nodelets&quot;); false: one agent_node process each (fault isolation)"/>
  <arg name="machines" default="" doc="machines YAML (docs/scale.md, &quot;Several machines&quot;: which agents run on which other machine, started there by ssh; empty = every node here"/>

  <arg name="config" value="$(find glocal_bringup)/config"/>
  <arg name="mission_file" value="$(eval arg('mission') if ('/' in arg('mission') or arg('mission').endswith('.yaml')) else arg('config') + '/missions/' + arg('mission') + '.yaml')"/>
  <!-- Nodes run in ~/.ros: make relative file args relative to where roslaunch was called. -->
  <arg name="result_file" value="$(eval arg('result') if (not arg('result') or arg('result').startswith('/')) else env('PWD') + '/' + arg('result'))"/>
  <arg name="bag_file" value="$(eval arg('bag') if arg('bag').startswith('/') else env('PWD') + '/' + arg('bag'))"/>
  <arg name="overlay_flag" value="$(eval ('--overlay ' + arg('params')) if arg('params') else '')"/>
  <arg name="machines_file" value="$(eval arg('machines') if (not arg('machines') or arg('machines').startswith('/')) else env('PWD') + '/' + arg('machines'))"/>
  <!-- The agents' launch file for machines:=, written anew for this launch (one name per launch). -->
  <arg name="machines_launch" value="/tmp/$(anon glocal_machines).launch"/>

  <!-- roslaunch ignores an argument this file does not declare (approch:=planner would run the
       default): refused here, naming it and the nearest declared one (when this is the file
       roslaunch was asked for; a file that includes it declares its own). -->
  <param name="launch_args" command="/usr/bin/python3 $(find glocal_bringup)/scripts/check_launch_args.py $(dirname)/benchmark.launch --roslaunch-parent"/>
  <!-- Validate everything first: a bad mission or parameter ends roslaunch here, non-zero
       (scripts/glocal_check.bash is rosrun glocal_planner glocal_check without its 0.3 s). Each
       check that fails stops roslaunch itself (launch_stop.py), so its line naming the file, field
       and value is the last one, not buried under roslaunch's RLException. -->
  <param name="mission_name" command="/usr/bin/python3 $(find glocal_bringup)/scripts/launch_stop.py bash $(find glocal_planner)/scripts/glocal_check.bash $(arg mission_file) --agents $(arg agents) --failures $(arg failures) --approach $(arg approach) --failure-kind '$(arg failure_kind)' --replan-ticks '$(arg replan_ticks)' --time '$(arg time)' --time-scale '$(arg time_scale)' --motion '$(arg motion)' --config-dir $(arg config) $(arg overlay_flag)"/>

  <!-- Lockstep: ROS time is the clock's simulated time. Wall time: ROS time is wall time (tf,
       actionlib and the navigation stack stamp and time out by it). -->
  <param name="/use_sim_time" value="$(eval arg('time') != 'wall')"/>

  <!-- Defaults, then the overlay, then the launch args (which win). -->
  <rosparam command="load" file="$(arg config)/system.yaml"/>
  <rosparam command="load" file="$(arg config)/agent.yaml" ns="agent"/>
  <rosparam command="load" file="$(arg config)/environment.yaml" ns="environment"/>
  <rosparam command="load" file="$(arg config)/clock.yaml" ns="clock"/>
  <rosparam command="load" file="$(arg config)/planner.yaml" ns="planner"/>
  <rosparam command="load" file="$(arg config)/viz.yaml" ns="viz"/>
  <rosparam command="load" file="$(arg params)" if="$(eval arg('params') != '')"/>
  <param name="mission_file" value="$(arg mission_file)"/>
  <param name="approach" value="$(arg approach)"/>
  <param name="seed" value="$(arg seed)"/>
  <param name="environment/failures" value="$(arg failures)"/>
  <param if="$(eval arg('failure_kind') != '')" name="environment/failure_kind" value="$(arg failure_kind)"/>
  <param if="$(eval arg('replan_ticks') != '')" name="replan_ticks" type="int" value="$(arg replan_ticks)"/>
  <param name="environment/result_file" value="$(arg result_file)"/>
  <param if="$(eval arg('rate') != '')" name="clock/max_rate_hz" type="double" value="$(arg rate)"/>
  <param if="$(eval arg('time') != '')" name="time" value="$(arg time)"/>
  <param if="$(eval arg('time') == 'wall')" name="replan_model" value="realtime"/>
  <param if="$(eval arg('time_scale') != '')" name="time_scale" type="double" value="$(arg time_scale)"/>
  <param if="$(eval arg('motion') != '')" name="motion" value="$(arg motion)"/>
  <!-- With record:=true the recorder is a clock observer too (record_ready stands in for it), so
       a bag starts at tick 0. -->
  <arg name="observer_list" value="$(eval '[' + ', '.join([o.strip() for o in arg('observers').strip('[]').split(',') if o.strip()] + (['record_ready'] if str(arg('record')).lower() in ('true', '1') else [])) + ']')"/>
  <rosparam if="$(eval arg('observer_list') != '[]')" param="clock/observers" subst_value="true">$(arg observer_list)</rosparam>

  <!-- The planner respawns when it dies; a re-plan it was computing is asked again (docs/faults.md. -->
  <node pkg="glocal_planner" type="planner_node" name="planner" respawn="true" output="$(arg output)"/>
  <!-- The clock respawns when it dies and resumes at the current tick (docs/faults.md); it sets
       clock/started once tick 0 is out, so a respawned one knows it is one. -->
  <param name="clock/started" type="bool" value="false"/>
  <node pkg="glocal_clock" type="clock_node" name="clock" respawn="true" output="$(arg output)"/>
  <!-- The medium of help requests and willingness replies (docs/scale.md. Stateless: it respawns
       when it dies, and a help request it lost goes again (agent/help_resend_s). -->
  <node pkg="glocal_environment" type="relay_node" name="relay" respawn="true" output="$(arg output)"/>
  <!-- Agents as nodelets: one process, named agents; the others take the agents' messages from it
       (glocal_ros/senders.h, agents_manager). -->
  <param if="$(eval arg('nodelets') and arg('machines') != '')" name="nodelets_refused"
         command="/usr/bin/python3 -c 'import sys; sys.exit(&quot;benchmark.launch: nodelets:=true runs every agent in one process here; it cannot go with machines:=&quot;)'"/>
  <!-- Always set: a parameter left from an earlier launch on the same master would otherwise stay. -->
  <param name="agents_manager" value="$(eval 'agents' if arg('nodelets') else '')"/>
  <node if="$(arg nodelets)" pkg="glocal_agent" type="agents_node" name="agents" required="false" output="$(arg output)">
    <param name="count" value="$(arg agents)"/>
  </node>
  <include unless="$(eval arg('machines') != '' or arg('nodelets'))" file="$(dirname)/agents.launch">
    <arg name="index" value="0"/>
    <arg name="count" value="$(arg agents)"/>
    <arg name="output" value="$(arg output)"/>
  </include>
  <!-- Several machines: a bad machines file ends roslaunch here, before any node starts. The
       command runs while this file is read, so the include below finds the file it wrote. -->
  <param if="$(eval arg('machines') != '')" name="machines"
         command="/usr/bin/python3 $(find glocal_bringup)/scripts/machines_launch.py $(arg machines_file) --agents $(arg agents) --out $(arg machines_launch) --output $(arg output)"/>
  <include if="$(eval arg('machines') != '')" file="$(arg machines_launch)"/>
  <!-- The environment after the agents: roslaunch stops nodes in the reverse order, so at the end
       of a launch the environment is told first and records the mission as shut down, before it
       could mistake an agent stopped by roslaunch for a crash (docs/faults.md). It respawns when
       it dies and resumes from its journal (docs/faults.md, "The environment respawns"); with
       environment/respawn it stays up after the end, and mission_end, the required node, ends
       the launch once the result is out (started before the environment, so stopped after it). -->
  <node if="$(arg required)" pkg="glocal_environment" type="mission_end_node" name="mission_end" required="true"
        output="$(arg output)"/>
  <param name="environment/respawn" type="bool" value="true"/>
  <!-- Names this launch's journal: launches on one roscore share its /run_id. -->
  <param name="environment/launch_id" value="$(anon glocal_launch)"/>
  <node pkg="glocal_environment" type="environment_node" name="environment" respawn="true" output="screen"/>

  <!-- The fleet stand-in behind move_base (docs/robots.md): it publishes the robots' tf. -->
  <group if="$(arg fleet)">
    <rosparam command="load" file="$(arg config)/fleet.yaml" ns="fleet"/>
    <rosparam param="fleet/faults" subst_value="true">$(arg fleet_faults)</rosparam>
    <node pkg="glocal_fleet" type="fleet_sim_node" name="fleet_sim" output="$(arg output)"/>
  </group>

  <!-- Watching (docs/running.md, &quot;Watching a mission&quot;: markers from the system's own topics, and RViz. -->
  <node if="$(arg viz)" pkg="glocal_viz" type="viz_node" name="viz" output="$(arg output)"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(arg config)/glocal.rviz" required="false"/>

  <arg name="record_topics" value="tick tick_report agent_state world_state help_request willingness_reply task_allocation plan failure mission_result /clock"/>
  <!-- Also recorded, not waited for: the map (only a mission with one has it), the robots' tf poses and routes. -->
  <arg name="record_outputs" value="$(eval 'map /tf ' + ' '.join('agent_%d/route' % i for i in range(int(arg('agents')))))"/>
  <node if="$(arg record)" pkg="rosbag" type="record" name="record" output="log" args="-O $(arg bag_file) $(arg record_topics) $(arg record_outputs)"/>
  <node if="$(arg record)" pkg="glocal_viz" type="record_ready.py" name="record_ready" output="log"
        args="record $(arg record_topics)"/>
</launch>
