rule: a failure leaves every unfinished unit a live agent that can do all of it
tests:
- _ctest_glocal_environment_gtest_glocal_environment_test
edits:
- file: src/glocal_environment/src/world_book.cpp
  anchor: |2
        for (int b : live) someone = someone || (b != except && (capabilities(b) & needs) == needs);
  replacement: |2
        glocal::CapabilityMask any = 0;
        for (int b : live) any |= b != except ? capabilities(b) : 0;
        someone = (any & needs) == needs;
