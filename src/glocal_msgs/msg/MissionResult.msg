# Published once by the environment when every task is complete (docs/design.md §4–6, docs/file-formats.md, "Result".
string mission               # mission name
string approach              # "glocal" or "planner"
uint64 seed                  # run seed
uint32 makespan_ticks        # ticks from the first tick to the last completion [ticks]
float64 tick_s               # simulated seconds per tick [s]
FailureRecord[] failures     # in order of injection
uint32 replans_planner       # failures repaired by a global re-plan
uint32 replans_agents        # failures repaired by local negotiation
uint32 tasks_total           # tasks in the mission
uint32 tasks_completed       # distinct tasks completed
uint32 executions            # task completions including repeats
TaskCompletion[] completions # first completion of every task
float64 wall_time_s          # wall-clock duration of the run [s]
string aborted               # "" when every task is complete; else why the mission had to stop
                             # (a task no live agent can do, a re-plan the planner never served)
