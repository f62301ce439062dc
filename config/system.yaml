# Run-wide parameters, loaded into the run's namespace and read by every node.

# Simulated seconds per clock tick [s], > 0. Default: 1.0.
tick_s: 1.0
# How a re-plan is charged in ticks (docs/design.md §3). Default: deterministic.
#   deterministic: the new plan takes effect replan_ticks ticks after the request; agents idle
#                  meanwhile; the same seed gives the same result file.
#   realtime:      the plan takes effect when it arrives; the clock keeps ticking (at most
#                  clock/max_rate_hz ticks per wall second) while the GA computes.
replan_model: deterministic
# Ticks a planner call costs in the deterministic model, >= 2 (the request tick and the tick in
# which the agents stop). Default: 5.
replan_ticks: 5
# Message loss, a fault to test against (docs/faults.md: the fraction in [0, 1) of world_state,
# agent_state, help_request and willingness_reply messages that each receiving node drops, drawn
# from the run seed. Default: 0 (ROS's TCP links lose nothing).
message_loss: 0.0
# With message_loss > 0: wall seconds after which a message nobody acted on is sent again (an
# agent's state until the tick's world state comes, the world state until the next tick, a help
# request until every reply is in), > 0. Default: 0.05.
resend_s: 0.05
# Wall seconds between two checks of a node's subscriptions against the publishers the master
# lists, > 0. roscpp never retries a link whose negotiation failed (a refused XML-RPC call, e.g.
# under load at start-up); a subscription short of links in two checks in a row is made anew.
# Agents, environment and clock check until they start, the planner for good. Default: 2.0.
relink_check_s: 2.0
# How the clock runs (docs/design.md §16). Default: lockstep.
#   lockstep: tick t + 1 starts when tick t is closed and every negotiation of it is over (the
#             paper's barrier): deterministic, negotiations take no simulated time.
#   wall:     a tick comes every tick_s / time_scale wall seconds whatever is under way: robots
#             keep moving while their team negotiates, a re-plan costs the time the GA takes.
#             Needs replan_model: realtime and clock/max_rate_hz: 0 (the launch arg time:=wall
#             sets replan_model).
time: lockstep
# With time: wall, simulated seconds per wall second, > 0: 1 on real robots; more runs a
# simulated mission (and the fleet stand-in) that much faster. Default: 1.0.
time_scale: 1.0
# How robots move (docs/robots.md). Default: simulated.
#   simulated:  each agent moves its robot along the travel model (straight lines, or the map's
#               free paths) at its speed.
#   navigation: each agent sends its robot move_base_msgs/MoveBaseAction goals through actionlib
#               (<robot>/move_base, frame map) and takes its pose from tf (map ->
#               <robot>/base_footprint); a goal aborted or rejected makes that task unreachable
#               for it (the others negotiate it). Needs time: wall. The launch arg
#               motion:=navigation also starts the fleet stand-in unless fleet:=false.
motion: simulated
