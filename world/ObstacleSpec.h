// An obstacle spec "kind:k=v,k=v" (what `--obstacle SPEC` takes) read with typed,
// range-checked keys. Every refusal is a std::invalid_argument "obstacle 'KIND': ...", the
// messages amos has always given (tests and scripts/golden.sh check them).
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace amos::world {

// One key of an obstacle kind.
struct KeySpec {
  std::string name;
  bool required = false;
  std::string text;  // required: the placeholder in --help (H); optional: the default as shown (0.5)
  double lo = 0, hi = 0;
  bool list = false;  // a '/'-separated list (stairs' lengths), every entry in [lo, hi]; always required
  double def() const;  // the default, the value of `text`
};

class ObstacleSpec {
 public:
  // Splits the text; throws on an item that is not key=value or a key given twice.
  static ObstacleSpec parse(const std::string& text);
  const std::string& kind() const { return kind_; }
  // The keys this kind takes; throws naming the first unknown key given.
  void declare(const std::vector<KeySpec>& keys);
  // A declared number key: its value (range-checked) or its default; throws if missing
  // though required or not a finite number.
  double num(const std::string& key) const;
  // A declared list key's entries, each range-checked.
  std::vector<double> list(const std::string& key) const;
  [[noreturn]] void fail(const std::string& what) const;  // "obstacle 'KIND': what"

 private:
  double parseNumber(const std::string& key, const std::string& s) const;
  std::string kind_;
  std::map<std::string, std::string> kv_;
  std::map<std::string, KeySpec> keys_;
};

// The lenient reading of a spec, for the lookups and labels that also see specs the model
// refuses: the kind and, in order, the items that have an '=', unchecked.
std::vector<std::pair<std::string, std::string>> looseItems(const std::string& text, std::string* kind);

}  // namespace amos::world
