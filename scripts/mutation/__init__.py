"""The mutation check's parts: the manifest of hand-written mutants, the scratch workspace, the
bounded selection and the generated operator sweep (scripts/mutation_check.py is the command)."""
