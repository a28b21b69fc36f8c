// Test helpers for the schema (schema/fields.h): where a key path sits in the JSON dump, and
// whether a Markdown file documents a key.
#pragma once
#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace pmvs::test {

// "perturbations.lighting[].start_s" -> "/perturbations/lighting/0/start_s".
inline std::string JsonPointer(const std::string& key_path) {
  std::string out = "/";
  for (std::size_t i = 0; i < key_path.size(); ++i) {
    if (key_path.compare(i, 2, "[]") == 0) {
      out += "/0";
      ++i;
    } else {
      out += key_path[i] == '.' ? '/' : key_path[i];
    }
  }
  return out;
}

// A Markdown file cut at its headings. A heading that names keys in backquotes ("### `servo`",
// "#### `lighting`" under "### `perturbations`") scopes its text to those keys; a key is
// documented when its heading's text has it in backquotes, relative to the heading
// ("luminance.gain" under `servo`) or with more of its path ("desired.depth_m").
class DocSections {
 public:
  explicit DocSections(const std::string& path) {
    std::ifstream in(path);
    std::string line;
    // (level, prefixes) of the headings enclosing the current line.
    std::vector<std::pair<int, std::vector<std::string>>> stack = {{0, {""}}};
    sections_.push_back({{""}, {}, {}});
    const std::regex tick("`([^`]+)`");
    while (std::getline(in, line)) {
      std::vector<std::string> names;
      for (std::sregex_iterator it(line.begin(), line.end(), tick), end; it != end; ++it) {
        names.push_back(Strip((*it)[1]));
      }
      const std::size_t level = line.find_first_not_of('#');
      if (level > 0 && level != std::string::npos && line[level] == ' ') {
        while (stack.back().first >= static_cast<int>(level)) stack.pop_back();
        std::vector<std::string> prefixes;
        for (const std::string& p : stack.back().second) {
          if (names.empty()) prefixes.push_back(p);
          for (const std::string& n : names) prefixes.push_back(p.empty() ? n : p + "." + n);
        }
        stack.push_back({static_cast<int>(level), prefixes});
        sections_.push_back({prefixes, {}, {}});
        continue;
      }
      sections_.back().text += line + "\n";
      sections_.back().tokens.insert(names.begin(), names.end());
    }
  }

  bool Documents(const std::string& key_path) const {
    const std::string path = Strip(key_path);
    for (const Section& s : sections_) {
      for (const std::string& p : s.prefixes) {
        std::string rel;
        if (p.empty()) {
          rel = path;
        } else if (path == p) {
          return true;  // the heading names it
        } else if (path.compare(0, p.size() + 1, p + ".") == 0) {
          rel = path.substr(p.size() + 1);
        } else {
          continue;
        }
        for (const std::string& t : s.tokens) {
          if (Covers(t, rel, path)) return true;
        }
      }
    }
    return false;
  }

  // The ```yaml blocks directly under the heading that names `key_path`.
  std::vector<std::string> YamlBlocks(const std::string& key_path) const {
    std::vector<std::string> out;
    for (const Section& s : sections_) {
      if (std::find(s.prefixes.begin(), s.prefixes.end(), key_path) == s.prefixes.end()) continue;
      std::size_t at = 0;
      while ((at = s.text.find("```yaml\n", at)) != std::string::npos) {
        const std::size_t begin = at + 8, end = s.text.find("```", begin);
        if (end == std::string::npos) break;
        out.push_back(s.text.substr(begin, end - begin));
        at = end + 3;
      }
    }
    return out;
  }

 private:
  struct Section {
    std::vector<std::string> prefixes;
    std::set<std::string> tokens;
    std::string text;
  };
  static std::string Strip(std::string s) {
    for (std::size_t i; (i = s.find("[]")) != std::string::npos;) s.erase(i, 2);
    return s;
  }
  static bool EndsWithPart(const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0 &&
           (s.size() == tail.size() || s[s.size() - tail.size() - 1] == '.');
  }
  // Token t documents rel (path relative to the heading) when it is rel, a longer dotted tail of
  // the full path, or a key under rel (a map documented by its keys).
  static bool Covers(const std::string& t, const std::string& rel, const std::string& path) {
    if (t == rel || t.compare(0, rel.size() + 1, rel + ".") == 0) return true;
    return t.size() > rel.size() && EndsWithPart(path, t) && EndsWithPart(t, rel);
  }
  std::vector<Section> sections_;
};

// The line of a Markdown table whose first cell is `first_cell` (in backquotes); "" if none.
inline std::string TableRow(const std::string& path, const std::string& first_cell) {
  std::ifstream in(path);
  const std::string start = "| `" + first_cell + "`";
  for (std::string line; std::getline(in, line);) {
    if (line.compare(0, start.size(), start) == 0) return line;
  }
  return "";
}

// True when `word` appears in text as a whole word (letters, digits and '_' around it break it).
inline bool HasWord(const std::string& text, const std::string& word) {
  const auto is_word = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  };
  for (std::size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) {
    const bool left = at == 0 || !is_word(text[at - 1]);
    const bool right = at + word.size() == text.size() || !is_word(text[at + word.size()]);
    if (left && right) return true;
  }
  return false;
}

}  // namespace pmvs::test
