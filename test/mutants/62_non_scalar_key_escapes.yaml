rule: a mission key that is not a plain name is rejected with the file named (found by glocal_fuzz)
tests:
- glocal_fuzz_readers
edits:
- file: src/glocal_core/src/mission_io.cpp
  anchor: |2
          if (!kv.first.IsScalar()) fail(prefix.empty() ? "(key)" : prefix, kv.first, "a key must be a plain name");
          const std::string key = kv.first.Scalar();
  replacement: |2
          const std::string key = kv.first.as<std::string>();
