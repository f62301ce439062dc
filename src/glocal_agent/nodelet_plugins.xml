<library path="lib/libglocal_agent_nodelet">
  <class name="glocal_agent/AgentNodelet" type="glocal_agent::AgentNodelet" base_class_type="nodelet::Nodelet">
    <description>One GLocal agent (the agent node's ROS API) as a nodelet; agents_node hosts many.</description>
  </class>
</library>
