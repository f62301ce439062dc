rule: a partial failure drops every unit needing the lost capability
tests:
- _ctest_glocal_agent_gtest_glocal_agent_test
edits:
- file: src/glocal_agent/src/agent_core.cpp
  anchor: |2
        const glocal::CapabilityMask needs = glocal::unitNeeds(mission_, unitOf(task));
  replacement: |2
        const glocal::CapabilityMask needs = glocal::CapabilityMask{1} << mission_.tasks[task].capability;
