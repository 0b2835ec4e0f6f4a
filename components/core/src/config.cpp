#include "phri/core/config.hpp"

#include <charconv>
#include <filesystem>
#include <map>

#include <sstream>

namespace phri::config {
namespace detail {
std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null: return "nothing";
    case YAML::NodeType::Scalar: return "'" + node.Scalar() + "'";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a mapping";
    default: return "an undefined node";
  }
}
}  // namespace detail

std::string formatNumber(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

Reader::Reader(YAML::Node node, std::shared_ptr<detail::Marks> marks, std::string path)
    : node_(std::move(node)), marks_(std::move(marks)), path_(std::move(path)) {
  if (marks_->line_of_key.count(path_) == 0) marks_->line_of_key[path_] = node_.Mark().line + 1;
  // YAML forbids a key twice in one mapping; yaml-cpp keeps both and lookups took the first.
  std::map<std::string, int> first_line;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.IsScalar() ? it->first.Scalar() : std::string();
    const auto [at, fresh] = first_line.emplace(key, it->first.Mark().line + 1);
    if (!fresh)
      failAt(it->first, path_.empty() ? key : path_ + "." + key,
             "duplicate key (first at line " + std::to_string(at->second) + ")");
  }
}

YAML::Node Reader::lookup(const std::string& key) {
  used_.insert(key);
  for (auto it = node_.begin(); it != node_.end(); ++it)
    if (it->first.Scalar() == key) {
      // validate() issues point at the key's line, not at where a block value starts.
      marks_->line_of_key[join(key)] = it->first.Mark().line + 1;
      return it->second;
    }
  return YAML::Node(YAML::NodeType::Undefined);
}

bool Reader::has(const std::string& key) const {
  for (auto it = node_.begin(); it != node_.end(); ++it)
    if (it->first.Scalar() == key) return true;
  return false;
}

void Reader::finish() const {
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (used_.count(key) == 0) {
      std::string known;
      for (const auto& k : used_) known += (known.empty() ? "" : ", ") + k;
      failAt(it->first, path_.empty() ? key : path_ + "." + key,
             "unknown key (expected one of: " + known + ")");
    }
  }
}

void Reader::fail(const std::string& key, const std::string& message) const {
  std::string full = path_.empty() ? key : path_ + "." + key;
  auto it = marks_->line_of_key.find(full);
  int line = it != marks_->line_of_key.end() ? it->second : node_.Mark().line + 1;
  throw Error(marks_->file + ":" + std::to_string(line) + ": " + full + ": " + message);
}

void Reader::failAt(const YAML::Node& node, const std::string& full_key,
                    const std::string& message) const {
  throw Error(marks_->file + ":" + std::to_string(node.Mark().line + 1) + ": " + full_key + ": " +
              message);
}

namespace detail {
std::size_t firstInvalidUtf8(const std::string& s) {
  const auto* p = reinterpret_cast<const unsigned char*>(s.data());
  const std::size_t n = s.size();
  for (std::size_t i = 0; i < n;) {
    const unsigned c = p[i];
    std::size_t len = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
    if (len == 0 || i + len > n) return i;
    for (std::size_t k = 1; k < len; ++k)
      if ((p[i + k] & 0xC0) != 0x80) return i;
    // Overlong forms, surrogates and code points past U+10FFFF are not UTF-8 either.
    const unsigned cp = len == 1 ? c
                        : len == 2 ? ((c & 0x1Fu) << 6 | (p[i + 1] & 0x3Fu))
                        : len == 3 ? ((c & 0x0Fu) << 12 | (p[i + 1] & 0x3Fu) << 6 | (p[i + 2] & 0x3Fu))
                                   : ((c & 0x07u) << 18 | (p[i + 1] & 0x3Fu) << 12 | (p[i + 2] & 0x3Fu) << 6 | (p[i + 3] & 0x3Fu));
    const unsigned min_cp[] = {0, 0, 0x80, 0x800, 0x10000};
    if (cp < min_cp[len] || (cp >= 0xD800 && cp <= 0xDFFF) || cp > 0x10FFFF) return i;
    i += len;
  }
  return std::string::npos;
}

std::string hexByte(char c) {
  static const char* digits = "0123456789ABCDEF";
  const auto u = static_cast<unsigned char>(c);
  return std::string("0x") + digits[u >> 4] + digits[u & 0xF];
}
}  // namespace detail

std::string Reader::scalar(const YAML::Node& node, const std::string& full_key,
                           const char* expected) const {
  if (!node.IsScalar())
    failAt(node, full_key, std::string("expected ") + expected + ", got " + detail::describe(node));
  return node.Scalar();
}

void Reader::raise(const Issues& issues, const detail::Marks& marks, const std::string& prefix) {
  if (issues.empty()) return;
  const Issue& first = issues.front();
  std::string full = prefix.empty() ? first.key : (first.key.empty() ? prefix : prefix + "." + first.key);
  // The line of the key itself, else of its closest parent that was read.
  int line = 1;
  for (std::string probe = full;; ) {
    auto it = marks.line_of_key.find(probe);
    if (it != marks.line_of_key.end()) { line = it->second; break; }
    auto cut = probe.find_last_of(".[");
    if (cut == std::string::npos) {
      auto root = marks.line_of_key.find("");
      if (root != marks.line_of_key.end()) line = root->second;
      break;
    }
    probe = probe.substr(0, cut);
  }
  throw Error(marks.file + ":" + std::to_string(line) + ": " + full + ": " + first.message);
}

YAML::Node parseFile(const std::string& file) {
  // Bounded before parsing: a config is kilobytes, and yaml-cpp builds the whole tree first (a
  // 50 MB list under an unknown key took a minute and 6 GB before its error).
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) throw Error(file + ": is a directory, expected a YAML file");
  const auto size = std::filesystem::file_size(file, ec);
  if (!ec && size > kMaxFileBytes)
    throw Error(file + ": expected at most " + std::to_string(kMaxFileBytes) + " bytes, got " + std::to_string(size));
  try {
    return YAML::LoadFile(file);
  } catch (const YAML::BadFile&) {
    throw Error(file + ": cannot open file");
  } catch (const YAML::ParserException& e) {
    throw Error(file + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg);
  }
}

YAML::Node parseString(const std::string& text, const std::string& name) {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw Error(name + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg);
  }
}

std::string Lister::dumpYamlFlow(const YAML::Node& n) {
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

bool Writer::has(const std::string& key) const { return node_[key].IsDefined(); }

void Writer::fail(const std::string& key, const std::string& message) const {
  throw Error("writing " + key + ": " + message);
}

std::string Writer::formatExact(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest round trip
  return std::string(buf, r.ptr);
}

std::string dumpYaml(const YAML::Node& node) {
  YAML::Emitter e;
  e.SetSeqFormat(YAML::Flow);
  e << node;
  return std::string(e.c_str()) + "\n";
}

}  // namespace phri::config
