# A plan made by the global planner: every live agent's ordered tasks.
string mission               # mission name
uint64 plan_id               # 0 = initial plan, then one per re-plan
uint32 requested_tick        # tick the re-plan was requested at (0 for the initial plan) [ticks]
uint32 effective_tick        # tick from which agents follow it; 0 = as soon as it arrives [ticks]
float64 makespan_s           # planned makespan from the planning state [s]
float64 planning_wall_time_s # wall time the GA took [s]
Assignment[] assignments     # every live agent (possibly with no tasks)
