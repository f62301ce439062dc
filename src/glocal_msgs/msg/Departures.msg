# Agents gone before tick 0, latched by the environment and sent again whenever one more goes:
# the others must not wait for their links or services (docs/design.md §10).
string[] agents              # agent names, in the order they went
