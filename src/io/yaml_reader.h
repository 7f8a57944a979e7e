#pragma once
// Strict, message-rich reading of YAML scenario files: every error names the
// file, the line, the dotted field path and what would fix it.
#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <string>
#include <vector>

namespace cartrailer::io {

class Field {
 public:
  Field(YAML::Node node, std::string file, std::string path)
      : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

  const std::string& path() const { return path_; }
  bool defined() const { return node_.IsDefined() && !node_.IsNull(); }
  bool IsMap() const { return node_.IsMap(); }
  bool IsSequence() const { return node_.IsSequence(); }
  bool IsScalar() const { return node_.IsScalar(); }

  // Throws Error("<file>:<line>: <path>: <message>").
  [[noreturn]] void Fail(const std::string& message) const;

  // The map's keys must all be in `allowed`.
  void AllowOnly(std::initializer_list<const char*> allowed) const;
  Field operator[](const std::string& key) const;  // may be undefined
  Field Required(const std::string& key) const;
  bool Has(const std::string& key) const;
  size_t size() const { return node_.size(); }
  Field operator[](size_t i) const;

  double Number() const;  // finite
  double Number(double fallback) const { return defined() ? Number() : fallback; }
  int Integer() const;
  int Integer(int fallback) const { return defined() ? Integer() : fallback; }
  bool Bool() const;
  bool Bool(bool fallback) const { return defined() ? Bool() : fallback; }
  std::string String() const;
  std::string String(const std::string& fallback) const { return defined() ? String() : fallback; }
  std::vector<double> Numbers() const;  // a sequence of finite numbers
  // A [low, high] pair with low < high.
  std::pair<double, double> Interval() const;

 private:
  YAML::Node node_;
  std::string file_;
  std::string path_;
};

}  // namespace cartrailer::io
