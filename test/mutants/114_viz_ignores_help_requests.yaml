rule: the viz node takes help requests, so a negotiation's task is highlighted from its request on
tests:
- rostest_viz_negotiation
edits:
- file: src/glocal_viz/src/viz_node.cpp
  anchor: |2
      help_sub_ = nh_.subscribe("help_request", 256, &VizNode::onHelpRequest, this, fast);
  replacement: ''
