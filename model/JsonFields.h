// Reading required fields from a JSON document with errors that name file and field.
#pragma once

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

namespace amos::model {

class JsonFields {
 public:
  JsonFields(const nlohmann::json& root, std::string file) : root_(root), file_(std::move(file)) {}

  // "a.b.c" -> the value; throws if missing.
  const nlohmann::json& at(const std::string& path) const;
  double number(const std::string& path) const;
  double positive(const std::string& path) const;
  double nonNegative(const std::string& path) const;
  double inRange(const std::string& path, double lo, double hi) const;
  std::string string(const std::string& path) const;
  [[noreturn]] void fail(const std::string& path, const std::string& what) const;
  const std::string& file() const { return file_; }

 private:
  const nlohmann::json& root_;
  std::string file_;
};

nlohmann::json parseJsonFile(const std::string& path);

}  // namespace amos::model
