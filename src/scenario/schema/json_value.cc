#include "scenario/schema/json_value.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace mm::scenario::detail {

Json Json::Object() {
  Json j;
  j.kind_ = Kind::kObject;
  return j;
}

Json Json::Array() {
  Json j;
  j.kind_ = Kind::kArray;
  return j;
}

Json Json::String(const std::string& s) {
  Json j;
  j.scalar_ = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      j.scalar_ += '\\';
      j.scalar_ += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof(buf), "\\u%04x", c);
      j.scalar_ += buf;
    } else {
      j.scalar_ += c;
    }
  }
  j.scalar_ += "\"";
  return j;
}

Json Json::Number(double v) {
  if (!std::isfinite(v)) throw std::invalid_argument("Json::Number: not finite");
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof(buf), v);
  Json j;
  j.scalar_.assign(buf, res.ptr);
  return j;
}

Json Json::Integer(long long v) {
  Json j;
  j.scalar_ = std::to_string(v);
  return j;
}

Json Json::Unsigned(unsigned long long v) {
  Json j;
  j.scalar_ = std::to_string(v);
  return j;
}

Json Json::Bool(bool v) {
  Json j;
  j.scalar_ = v ? "true" : "false";
  return j;
}

Json& Json::Set(const std::string& key, Json value) {
  for (auto& m : members_) {
    if (m.first == key) {
      m.second = std::move(value);
      return *this;
    }
  }
  members_.emplace_back(key, std::move(value));
  return *this;
}

Json& Json::Push(Json value) {
  members_.emplace_back("", std::move(value));
  return *this;
}

bool Json::Has(const std::string& key) const {
  for (const auto& m : members_) {
    if (m.first == key) return true;
  }
  return false;
}

std::string Json::Dump(int indent) const {
  if (kind_ == Kind::kScalar) return scalar_;
  const bool object = kind_ == Kind::kObject;
  if (members_.empty()) return object ? "{}" : "[]";
  bool flat = !object;
  for (const auto& m : members_) flat = flat && m.second.kind_ == Kind::kScalar;
  std::string out = object ? "{" : "[";
  const std::string pad(indent + 2, ' ');
  for (std::size_t i = 0; i < members_.size(); ++i) {
    out += i ? "," : "";
    if (flat) {
      out += (i ? " " : "") + members_[i].second.Dump(0);
      continue;
    }
    out += "\n" + pad;
    if (object) out += String(members_[i].first).scalar_ + ": ";
    out += members_[i].second.Dump(indent + 2);
  }
  if (!flat) out += "\n" + std::string(indent, ' ');
  return out + (object ? "}" : "]");
}

}  // namespace mm::scenario::detail
