rule: a real given for an integer parameter is an error, not truncated
tests:
- _ctest_glocal_ros_rostest_test_params.test
edits:
- file: src/glocal_ros/src/params.cpp
  anchor: |2
      if (value.getType() != XmlRpc::XmlRpcValue::TypeInt) throw ParamError("param " + name + ": must be an integer");
  replacement: |2
      if (value.getType() == XmlRpc::XmlRpcValue::TypeDouble) return static_cast<int>(static_cast<double>(value));
      if (value.getType() != XmlRpc::XmlRpcValue::TypeInt) throw ParamError("param " + name + ": must be an integer");
