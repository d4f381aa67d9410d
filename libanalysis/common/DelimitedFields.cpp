// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/common/DelimitedFields.h"

#include <map>

namespace powdertwin::text {

std::vector<Field> splitFields(std::string_view line, char delimiter) {
  std::vector<Field> fields;
  splitFieldsInto(line, delimiter, fields);
  return fields;
}

void splitFieldsInto(std::string_view line, char delimiter, std::vector<Field>& fields) {
  std::size_t n = 0;
  // The next field's storage: one of an earlier row's (its string keeps its capacity) or a new one.
  const auto next = [&]() -> Field& {
    if (n == fields.size()) fields.emplace_back();
    return fields[n++];
  };
  std::size_t i = 0;
  while (true) {
    std::size_t start = i;
    // Skip leading blanks to find the field's first character (for its column).
    while (start < line.size() && (line[start] == ' ' || line[start] == '\t') && line[start] != delimiter) ++start;
    if (start < line.size() && line[start] == '"') {
      Field& f = next();
      f.column = characterColumn(line, start);
      std::size_t j = start + 1;
      std::string value;
      while (j < line.size()) {
        if (line[j] == '"') {
          if (j + 1 < line.size() && line[j + 1] == '"') {
            value.push_back('"');
            j += 2;
            continue;
          }
          ++j;
          break;
        }
        value.push_back(line[j++]);
      }
      while (j < line.size() && line[j] != delimiter) ++j;
      f.text.assign(trim(value));
      if (j >= line.size()) break;
      i = j + 1;
      continue;
    }
    std::size_t end = line.find(delimiter, i);
    if (end == std::string_view::npos) end = line.size();
    std::string_view raw = line.substr(i, end - i);
    std::string_view t = trim(raw);
    const std::size_t offset = t.empty() ? i : static_cast<std::size_t>(t.data() - line.data());
    Field& f = next();
    f.column = characterColumn(line, offset);
    f.text.assign(t);
    if (end >= line.size()) break;
    i = end + 1;
  }
  fields.resize(n);
}

char detectDelimiter(const std::vector<TextLine>& lines) {
  char best = '\0';
  std::size_t bestScore = 0;
  for (char d : {'\t', ';', ','}) {
    // Score: the number of lines sharing the most common field count (>= 2).
    std::map<std::size_t, std::size_t> counts;
    for (const auto& l : lines) {
      if (trim(l.text).empty()) continue;
      const std::size_t n = splitFields(l.text, d).size();
      if (n >= 2) ++counts[n];
    }
    std::size_t score = 0;
    for (auto [n, c] : counts) score = std::max(score, c);
    if (score > bestScore) {
      bestScore = score;
      best = d;
    }
  }
  return best;
}

const char* delimiterName(char delimiter) {
  switch (delimiter) {
    case '\t': return "tab";
    case ';': return "semicolon";
    case ',': return "comma";
    default: return "none";
  }
}

}  // namespace powdertwin::text
