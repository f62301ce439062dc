<?xml version="1.0"?>
<!-- One agent node; its parameters come from the run namespace (agent/*, tick_s, approach, ...). -->
<launch>
  <arg name="agent" doc="mission agent name this node plays"/>
  <arg name="output" default="log" doc="log | screen"/>
  <arg name="machine" default="" doc="roslaunch machine to run on (a machine element of scripts/machines_launch.py); empty = here"/>
  <!-- Not required: a robot that crashes is a failure the mission repairs (docs/faults.md. -->
  <node unless="$(eval arg('machine') != '')" pkg="glocal_agent" type="agent_node" name="$(arg agent)_node"
        required="false" output="$(arg output)">
    <param name="agent" value="$(arg agent)"/>
  </node>
  <node if="$(eval arg('machine') != '')" machine="$(arg machine)" pkg="glocal_agent" type="agent_node"
        name="$(arg agent)_node" required="false" output="$(arg output)">
    <param name="agent" value="$(arg agent)"/>
  </node>
</launch>
