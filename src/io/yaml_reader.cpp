#include "cartrailer/io/yaml_reader.h"

#include <cmath>
#include <map>
#include <sstream>

#include "cartrailer/model/error.h"

namespace cartrailer::io {
namespace {

constexpr const char* kNonScalarKey =
    "a key must be a plain name (this one is a list, a map or empty); write 'name: value'";

void CheckKeysAt(const YAML::Node& node, const std::string& file, const std::string& path) {
  if (node.IsSequence()) {
    for (size_t i = 0; i < node.size(); ++i) CheckKeysAt(node[i], file, path + "[" + std::to_string(i) + "]");
    return;
  }
  if (!node.IsMap()) return;
  std::map<std::string, int> first_line;  // key -> 1-based line of its first occurrence
  for (const auto& kv : node) {
    if (!kv.first.IsScalar()) Field(kv.first, file, path).Fail(kNonScalarKey);
    const std::string& key = kv.first.Scalar();
    const int line = kv.first.Mark().line + 1;
    const std::string child = path.empty() ? key : path + "." + key;
    const auto [it, inserted] = first_line.emplace(key, line);
    if (!inserted) {
      Field(kv.first, file, child)
          .Fail("duplicate key '" + key + "' (first given at line " + std::to_string(it->second) +
                ", again at line " + std::to_string(line) + "); keep one");
    }
    CheckKeysAt(kv.second, file, child);
  }
}

}  // namespace

void CheckKeys(const YAML::Node& root, const std::string& file) { CheckKeysAt(root, file, ""); }

void Field::Fail(const std::string& message) const {
  std::ostringstream m;
  m << file_;
  if (node_.IsDefined() && node_.Mark().line >= 0) m << ":" << node_.Mark().line + 1;
  m << ": " << (path_.empty() ? "(top level)" : path_) << ": " << message;
  throw Error(m.str());
}

void Field::AllowOnly(std::initializer_list<const char*> allowed) const {
  if (!node_.IsMap()) Fail("expected a map of keys");
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar()) Field(kv.first, file_, path_).Fail(kNonScalarKey);
    const std::string key = kv.first.as<std::string>();
    bool ok = false;
    for (const char* a : allowed) ok = ok || key == a;
    if (!ok) {
      std::string list;
      for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
      Field(kv.first, file_, path_).Fail("unknown key '" + key + "'; allowed keys are: " + list);
    }
  }
}

Field Field::operator[](const std::string& key) const {
  const std::string p = path_.empty() ? key : path_ + "." + key;
  if (!node_.IsMap()) return Field(YAML::Node(YAML::NodeType::Undefined), file_, p);
  return Field(node_[key], file_, p);
}

bool Field::Has(const std::string& key) const { return node_.IsMap() && node_[key].IsDefined(); }

Field Field::Required(const std::string& key) const {
  if (!node_.IsMap()) Fail("expected a map with the key '" + key + "'");
  Field f = (*this)[key];
  if (!f.defined()) Fail("missing required key '" + key + "'");
  return f;
}

Field Field::operator[](size_t i) const {
  return Field(node_[i], file_, path_ + "[" + std::to_string(i) + "]");
}

double Field::Number() const {
  if (!defined()) Fail("missing; give a number");
  if (!node_.IsScalar()) Fail("expected a number");
  double v;
  try {
    v = node_.as<double>();
  } catch (const YAML::Exception&) {
    Fail("expected a number, got '" + node_.Scalar() + "'");
  }
  if (!std::isfinite(v)) Fail("is " + node_.Scalar() + "; give a finite number");
  return v;
}

int Field::Integer() const {
  const double v = Number();
  if (v != std::floor(v) || std::abs(v) > 1e9) Fail("expected an integer, got '" + node_.Scalar() + "'");
  return static_cast<int>(v);
}

bool Field::Bool() const {
  if (!node_.IsScalar()) Fail("expected true or false");
  try {
    return node_.as<bool>();
  } catch (const YAML::Exception&) {
    Fail("expected true or false, got '" + node_.Scalar() + "'");
  }
}

std::string Field::String() const {
  if (!defined() || !node_.IsScalar()) Fail("expected a string");
  return node_.Scalar();
}

std::vector<double> Field::Numbers() const {
  if (!node_.IsSequence()) Fail("expected a list of numbers, like [1, 2]");
  std::vector<double> out;
  for (size_t i = 0; i < node_.size(); ++i) out.push_back((*this)[i].Number());
  return out;
}

std::pair<double, double> Field::Interval() const {
  const std::vector<double> v = Numbers();
  if (v.size() != 2) Fail("expected [low, high]");
  if (!(v[0] < v[1])) Fail("expected [low, high] with low < high");
  return {v[0], v[1]};
}

}  // namespace cartrailer::io
