# Overlay for the rostests whose checker expects every failure repaired locally
# (mission_failures.test, local_repair.test, research.test): t_w of 30 wall seconds in place of
# the paper's 5. Their oracle rests on every live agent's reply arriving within t_w; on a starved
# 2-core host (sanitizer builds, two tests at a time) a reply once took longer, the task went to
# the planner and the checker failed a correct run. Replies normally come within milliseconds and
# every live agent replies, so the wait ends long before t_w: the longer bound costs no time.
# The reply timeout itself is tested in the Negotiator's gtests (src/glocal_agent/test).
agent: {reply_timeout_s: 30.0}
