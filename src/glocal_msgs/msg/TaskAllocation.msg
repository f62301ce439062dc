# Outcome of one negotiation, broadcast by the lock holder.
uint64 request_id            # the HelpRequest it answers
string negotiator            # lock holder that ran the negotiation
string task                  # re-allocated task
string winner                # agent that takes it; empty when the negotiation failed
float64 value                # winner's willingness + utility [1/m]
uint32 tick                  # tick of the decision [ticks]
