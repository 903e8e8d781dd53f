// Parsing JSON that comes from outside (issue 33, classes 6 and 11). Every file amos reads
// goes through parseJson, which refuses two things nlohmann's parser accepts:
//  * nesting deeper than kJsonDepthLimit: a value 100 000 levels deep overflowed the stack
//    in the recursive code that handles the parsed value (dump, comparison, copies);
//  * a key repeated within one object: the last one won silently ("mass" twice gave
//    another trunk; "trials" twice another grid).
// Header only, like ReadFile.h: every module that reads JSON uses it (they all link
// nlohmann_json), and they share no compiled library.
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace amos {

// Real files nest a few levels (a description 6, a report bundle's manifest 9); 512 is far
// beyond any.
inline constexpr int kJsonDepthLimit = 512;

// Thrown for the two refusals; what() names the input (and the line or the key).
struct JsonInputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

namespace json_input {

// Throws when TEXT opens more than kJsonDepthLimit arrays or objects at once. Brackets in
// strings do not count; on valid JSON this is the depth the parser reaches, and it runs
// before the parser so that nothing deep is ever built.
inline void checkDepth(const std::string& text, const std::string& where) {
  const std::size_t nl = text.find('\n');
  const bool lines = nl != std::string::npos && nl + 1 < text.size();  // several lines: name the line
  int depth = 0;
  long line = 1;
  bool inString = false, escaped = false;
  for (const char ch : text) {
    if (ch == '\n') ++line;
    if (inString) {
      if (escaped) escaped = false;
      else if (ch == '\\') escaped = true;
      else if (ch == '"') inString = false;
    } else if (ch == '"') {
      inString = true;
    } else if (ch == '[' || ch == '{') {
      if (++depth > kJsonDepthLimit)
        throw JsonInputError(where + (lines ? ":" + std::to_string(line) : "") + ": nested deeper than " +
                             std::to_string(kJsonDepthLimit) + " levels (the limit for JSON input)");
    } else if (ch == ']' || ch == '}') {
      --depth;
    }
  }
}

// The open containers while parsing, to name a repeated key by its path (trunk.mass,
// cells[3].mean) and to know each object's keys so far.
struct Frame {
  bool object = false;
  std::set<std::string> keys;  // objects: the keys so far
  std::string key;             // objects: the current member
  std::size_t index = 0;       // arrays: the current element
};

inline std::string pathOf(const std::vector<Frame>& frames, const std::string& key) {
  std::string p;
  for (std::size_t i = 0; i + 1 < frames.size(); ++i)
    p += frames[i].object ? (p.empty() ? "" : ".") + frames[i].key : "[" + std::to_string(frames[i].index) + "]";
  return p + (p.empty() ? "" : ".") + key;
}

}  // namespace json_input

// TEXT parsed as JSON. WHERE names the input in messages: the file, or "FILE:LINE" for one
// line of a .jsonl. Throws JsonInputError for nesting deeper than kJsonDepthLimit (naming
// the line when TEXT has several) and for a repeated key (naming its path); nlohmann's
// exceptions as json::parse otherwise (parse_error, out_of_range for 1e400).
inline nlohmann::json parseJson(const std::string& text, const std::string& where) {
  using nlohmann::json;
  json_input::checkDepth(text, where);
  std::vector<json_input::Frame> frames;
  auto endOfValue = [&]() {
    if (!frames.empty() && !frames.back().object) ++frames.back().index;
  };
  const json::parser_callback_t check = [&](int, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
      case json::parse_event_t::array_start:
        frames.emplace_back();
        frames.back().object = event == json::parse_event_t::object_start;
        break;
      case json::parse_event_t::key: {
        json_input::Frame& f = frames.back();
        f.key = parsed.get<std::string>();
        if (!f.keys.insert(f.key).second)
          throw JsonInputError(where + ": duplicate key \"" + json_input::pathOf(frames, f.key) +
                               "\" (a key may appear only once in an object)");
        break;
      }
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        frames.pop_back();
        endOfValue();
        break;
      case json::parse_event_t::value:
        endOfValue();
        break;
    }
    return true;
  };
  return json::parse(text, check);
}

}  // namespace amos
