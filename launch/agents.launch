<?xml version="1.0"?>
<!-- Agent nodes agent_<index> .. agent_<count-1>, one per robot: starts one and includes itself
     for the rest (roslaunch has no loop). The mission's agents must be named agent_0, agent_1, ... -->
<launch>
  <arg name="index" doc="first agent index to start"/>
  <arg name="count" doc="number of agents"/>
  <arg name="output" default="log" doc="log | screen"/>
  <include file="$(dirname)/agent.launch">
    <arg name="agent" value="agent_$(arg index)"/>
    <arg name="output" value="$(arg output)"/>
  </include>
  <include if="$(eval arg('index') + 1 &lt; arg('count'))" file="$(dirname)/agents.launch">
    <arg name="index" value="$(eval arg('index') + 1)"/>
    <arg name="count" value="$(arg count)"/>
    <arg name="output" value="$(arg output)"/>
  </include>
</launch>
