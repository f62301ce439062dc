# Overlay for test/navigation.test: a robot whose tf pose is not updated (or that does not move
# while it has a goal) for 2 wall seconds counts as failed, so the frozen robot is found well
# before the first injected failure can hit it.
agent:
  pose_timeout_s: 2.0
