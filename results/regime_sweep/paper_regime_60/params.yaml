# The regime that reproduces the paper (README "Research: regimes"): the seeded first-replies
# model (local repair 67-88 % of failures, as the paper's) and a re-plan cost of 60 ticks.
agent: {reply_policy: first_seeded}
