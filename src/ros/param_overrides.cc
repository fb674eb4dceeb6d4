#include "ros/param_overrides.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include <ros/param.h>
#include <ros/this_node.h>

namespace mm::ros {
namespace {

std::string YamlOf(XmlRpc::XmlRpcValue& v, const std::string& name) {
  switch (v.getType()) {
    case XmlRpc::XmlRpcValue::TypeBoolean:
      return static_cast<bool>(v) ? "true" : "false";
    case XmlRpc::XmlRpcValue::TypeInt:
      return std::to_string(static_cast<int>(v));
    case XmlRpc::XmlRpcValue::TypeDouble: {
      char text[32];
      std::snprintf(text, sizeof text, "%.17g", static_cast<double>(v));
      return text;
    }
    case XmlRpc::XmlRpcValue::TypeString:
      return static_cast<std::string>(v);
    case XmlRpc::XmlRpcValue::TypeArray: {
      std::string list = "[";
      for (int i = 0; i < v.size(); ++i) list += (i ? ", " : "") + YamlOf(v[i], name);
      return list + "]";
    }
    default:
      throw std::runtime_error("parameter " + name +
                               ": only booleans, numbers, strings and lists become scenario "
                               "keys (give a nested section as one parameter per key)");
  }
}

}  // namespace

std::vector<std::string> ParamOverrides(const std::string& section) {
  std::vector<std::string> names;
  ::ros::param::getParamNames(names);
  std::sort(names.begin(), names.end());
  const std::string prefix = ::ros::this_node::getName() + "/" + section + "/";
  std::vector<std::string> overrides;
  for (const std::string& name : names) {
    if (name.compare(0, prefix.size(), prefix) != 0) continue;
    XmlRpc::XmlRpcValue value;
    if (!::ros::param::get(name, value)) continue;
    std::string key = section + "." + name.substr(prefix.size());
    std::replace(key.begin(), key.end(), '/', '.');
    overrides.push_back(key + "=" + YamlOf(value, name));
  }
  return overrides;
}

}  // namespace mm::ros
