# The ordered tasks of one agent inside a plan.
string agent                 # agent name
string[] tasks               # task names in execution order
