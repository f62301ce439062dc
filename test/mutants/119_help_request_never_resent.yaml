rule: a help request still missing replies goes again, so one a dead relay lost is answered once it respawned
tests:
- _ctest_glocal_agent_gtest_glocal_agent_test
- glocal_fault_relay_crash_during_negotiation
edits:
- file: src/glocal_agent/src/negotiator.cpp
  anchor: |2
      n.resend_s = run.message_loss > 0 ? run.resend_s : run.help_resend_s;
  replacement: |2
      n.resend_s = run.message_loss > 0 ? run.resend_s : 0.0;
