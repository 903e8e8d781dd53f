// Counts in human-readable text: "1 record", "2 records", "0 runs". One helper for every
// line a person reads (report pages, CLI progress and summaries), so no "1 records".
#pragma once

#include <string>

namespace amos {

// "N WORD" with WORD in the plural unless N is 1; the plural is WORD + "s" unless given
// (e.g. plural(n, "repetition"), plural(n, "bus", "buses")).
template <typename Int>
std::string plural(Int n, const std::string& word, const std::string& plural_word = "") {
  const bool one = n == static_cast<Int>(1);
  return std::to_string(n) + " " + (one ? word : (plural_word.empty() ? word + "s" : plural_word));
}

}  // namespace amos
