# Generated mutants judged equivalent by hand (docs/testing.md, "Generated mutants"):
# id: why no test could tell the mutant from the original.
{}
