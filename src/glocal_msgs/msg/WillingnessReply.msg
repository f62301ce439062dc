# Reply to a HelpRequest (paper eqs. 2-4).
uint64 request_id            # the HelpRequest it answers
string requester             # agent that sent the request
string responder             # agent replying
string task                  # task of the request
float64 willingness          # w_i(t) in [-1, 1]; negative = cannot help (no capability) [1]
float64 utility              # u = 1/d, d = min distance from the agent or its tasks [1/m]
uint32 tick                  # tick of the reply [ticks]
