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
  // 1-based line of the node in the file, 0 when unknown (an absent key).
  int line() const { return node_.IsDefined() && node_.Mark().line >= 0 ? node_.Mark().line + 1 : 0; }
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

// Checks the keys of every map in the tree under `root`: each must be a plain
// scalar (`? [a, b]` keys are refused) and appear once (yaml-cpp keeps both
// pairs of a duplicated key and lookups silently return the first, so
// `width: 1` then `width: 18.5` would plan with 1). Throws Error
// "<file>:<line>: <path>: ..." naming the second occurrence and the first's line.
void CheckKeys(const YAML::Node& root, const std::string& file);

}  // namespace cartrailer::io
