#include "io/toml_guard.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "models/scene.hpp"

namespace wavetank {

namespace {

bool bare(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
}

class Scanner {
 public:
  Scanner(std::string_view s, const std::string& source) : s_(s), source_(source) {}

  void run() {
    bool key_pos = true;  // a line start outside arrays, or after '{' or ',' in an inline table
    while (!end()) {
      const char c = s_[i_];
      if (c == '\n') {
        ++line_;
        ++i_;
        // a key may follow (an unclosed inline table counts as one too, conservatively)
        if (stack_.empty() || stack_.back().open == '{') key_pos = true;
        continue;
      }
      if (c == ' ' || c == '\t' || c == '\r') {
        ++i_;
        continue;
      }
      if (c == '#') {
        while (!end() && s_[i_] != '\n') ++i_;
        continue;
      }
      if (key_pos) {
        key_pos = false;
        if (stack_.empty() && c == '[') {  // [table] or [[array of tables]]: its keys sit this deep
          ++i_;
          if (!end() && s_[i_] == '[') ++i_;
          header_ = key();
          depth_ = header_;
          check();
          continue;
        }
        const int parts = key();
        if (parts > 0) {
          depth_ = (stack_.empty() ? header_ : stack_.back().depth) + parts;
          check();
          continue;
        }
        if (end()) break;
      }
      const char v = s_[i_];
      if (v == '"' || v == '\'') {
        string();
      } else if (v == '[' || v == '{') {
        ++i_;
        stack_.push_back({v, ++depth_});
        check();
        if (v == '{') key_pos = true;
      } else if (v == ']' || v == '}') {
        ++i_;
        if (!stack_.empty()) stack_.pop_back();
        depth_ = stack_.empty() ? header_ : stack_.back().depth;
      } else if (v == ',') {
        ++i_;
        if (!stack_.empty() && stack_.back().open == '{') key_pos = true;
        if (!stack_.empty()) depth_ = stack_.back().depth;
      } else {
        ++i_;
      }
    }
  }

 private:
  struct Open {
    char open;
    int depth;
  };
  bool end() const { return i_ >= s_.size(); }
  void check() const {
    if (depth_ > kMaxTomlDepth)
      throw SceneError(source_, "line " + std::to_string(line_) + ": nested deeper than " +
                                    std::to_string(kMaxTomlDepth) +
                                    " levels (dotted key parts, [table] headers, inline tables and arrays)");
  }
  void ws() {
    while (!end() && (s_[i_] == ' ' || s_[i_] == '\t')) ++i_;
  }
  // A string of any of TOML's four kinds, from its opening quote.
  void string() {
    const char q = s_[i_];
    if (s_.substr(i_, 3) == std::string(3, q)) {
      i_ += 3;
      while (!end()) {
        if (s_[i_] == '\n') ++line_;
        if (q == '"' && s_[i_] == '\\') {
          if (i_ + 1 < s_.size() && s_[i_ + 1] == '\n') ++line_;
          i_ += 2;
          continue;
        }
        if (s_.substr(i_, 3) == std::string(3, q)) {
          i_ += 3;
          while (!end() && s_[i_] == q) ++i_;  // up to two quotes may end the content
          return;
        }
        ++i_;
      }
      return;
    }
    ++i_;
    while (!end() && s_[i_] != q && s_[i_] != '\n') i_ += (q == '"' && s_[i_] == '\\') ? 2 : 1;
    if (!end() && s_[i_] == q) ++i_;
  }
  // A (dotted) key: its number of parts, 0 when there is none here.
  int key() {
    int parts = 0;
    for (;;) {
      ws();
      if (end()) break;
      const char c = s_[i_];
      if (c == '"' || c == '\'') string();
      else if (bare(c))
        while (!end() && bare(s_[i_])) ++i_;
      else break;
      ++parts;
      ws();
      if (end() || s_[i_] != '.') break;
      ++i_;
    }
    return parts;
  }

  std::string_view s_;
  const std::string& source_;
  std::size_t i_ = 0;
  int line_ = 1, header_ = 0, depth_ = 0;
  std::vector<Open> stack_;
};

}  // namespace

std::string read_scene_text(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto st = fs::status(path, ec);
  if (ec || !fs::exists(st)) throw SceneError(path, "cannot read scene file (no such file)");
  if (fs::is_directory(st)) throw SceneError(path, "is a directory, not a scene file");
  if (!fs::is_regular_file(st)) throw SceneError(path, "is not a regular file (a scene is a .toml file)");
  const auto size = fs::file_size(path, ec);
  if (!ec && size > kMaxSceneBytes)
    throw SceneError(path, "is " + std::to_string(size) + " bytes, more than a scene file may be (" +
                               std::to_string(kMaxSceneBytes) + ")");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(path, "cannot read scene file");
  std::stringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw SceneError(path, "cannot read scene file");
  return ss.str();
}

void check_toml_nesting(std::string_view text, const std::string& source) { Scanner(text, source).run(); }

int dotted_key_depth(std::string_view key, const std::string& what) {
  int parts = 1;
  for (char c : key) parts += c == '.';
  if (parts > kMaxTomlDepth)
    throw SceneError(what, "a key of " + std::to_string(parts) + " dotted parts, more than " +
                               std::to_string(kMaxTomlDepth));
  return parts;
}

}  // namespace wavetank
