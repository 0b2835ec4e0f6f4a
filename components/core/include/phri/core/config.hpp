// Strict YAML configuration loading (Drake-style): one struct per section, defaults in code,
// unknown or missing keys are errors, a validate() beside each struct. Every error names the
// file, the line and the key path: "robot.yaml:12: joints[2].alpha_deg: expected a number, got 'x'".
#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

namespace phri::config {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A problem found by a validate(): the key path relative to the section, and what is wrong.
struct Issue {
  std::string key;
  std::string message;
};
using Issues = std::vector<Issue>;

namespace detail {
struct Marks {
  std::string file;
  std::map<std::string, int> line_of_key;  // full key path -> 1-based line
};
std::string describe(const YAML::Node& node);
std::size_t firstInvalidUtf8(const std::string& s);  // npos: valid
std::string hexByte(char c);                          // "0xFF"
}  // namespace detail

class Reader;

template <class T, class = void>
struct HasRead : std::false_type {};
template <class T>
struct HasRead<T, std::void_t<decltype(std::declval<T&>().read(std::declval<Reader&>()))>>
    : std::true_type {};

// Drake's manner: a struct's one field list, `template <class A> void fields(A& a)`, serves both the
// Reader (read, strict) and the Writer (write, the same keys in the same order).
template <class T, class = void>
struct HasFields : std::false_type {};
template <class T>
struct HasFields<T, std::void_t<decltype(std::declval<T&>().fields(std::declval<Reader&>()))>>
    : std::true_type {};

// Enums are parsed at load time, never compared as strings in a loop. An enum E is read and written
// by name when its namespace declares `constexpr auto enumNames(E)` (found by ADL) returning an
// array of EnumName<E>, in the order the error message lists them.
template <class E>
struct EnumName {
  const char* name;
  E value;
};
template <class E, class = void>
struct HasEnumNames : std::false_type {};
template <class E>
struct HasEnumNames<E, std::void_t<decltype(enumNames(std::declval<E>()))>> : std::true_type {};

// "a", "a or b", "a, b or c".
template <class E>
std::string enumChoices() {
  const auto names = enumNames(E{});
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) s += i + 1 == names.size() ? " or " : ", ";
    s += names[i].name;
  }
  return s;
}
template <class E>
const char* enumName(E value) {
  for (const auto& n : enumNames(E{}))
    if (n.value == value) return n.name;
  return "?";
}
// The value named `s`; false if none is.
template <class E>
bool enumFromName(const std::string& s, E& out) {
  for (const auto& n : enumNames(E{}))
    if (s == n.name) {
      out = n.value;
      return true;
    }
  return false;
}

template <class T>
struct IsOptional : std::false_type {};
template <class T>
struct IsOptional<std::optional<T>> : std::true_type {};

template <class T, class = void>
struct HasValidate : std::false_type {};
template <class T>
struct HasValidate<T, std::void_t<decltype(std::declval<const T&>().validate())>> : std::true_type {};

// Reads one YAML mapping. Each key must be consumed by required() or optional();
// finish() rejects whatever is left.
class Reader {
 public:
  Reader(YAML::Node node, std::shared_ptr<detail::Marks> marks, std::string path);

  template <class T>
  void required(const std::string& key, T& out) {
    YAML::Node child = lookup(key);
    if (!child.IsDefined()) fail(key, "missing required key");
    parse(child, join(key), out);
  }

  template <class T>
  void optional(const std::string& key, T& out) {
    YAML::Node child = lookup(key);
    if (child.IsDefined() && !child.IsNull()) parse(child, join(key), out);
  }

  bool has(const std::string& key) const;
  void finish() const;
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;

  const std::string& path() const { return path_; }
  const std::string& file() const { return marks_->file; }

  // Throws the first issue with its file and line. `prefix` is the section's key path.
  static void raise(const Issues& issues, const detail::Marks& marks, const std::string& prefix);
  std::shared_ptr<detail::Marks> marks() const { return marks_; }

 private:
  YAML::Node lookup(const std::string& key);
  std::string join(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  [[noreturn]] void failAt(const YAML::Node& node, const std::string& full_key,
                           const std::string& message) const;

  template <class T>
  void parse(const YAML::Node& node, const std::string& full_key, T& out) {
    marks_->line_of_key.emplace(full_key, node.Mark().line + 1);
    if constexpr (IsOptional<T>::value) {
      typename T::value_type value{};
      parse(node, full_key, value);
      out = std::move(value);
    } else if constexpr (std::is_enum_v<T> && HasEnumNames<T>::value) {
      const std::string choices = enumChoices<T>();
      const std::string s = scalar(node, full_key, choices.c_str());
      if (!enumFromName(s, out)) failAt(node, full_key, "expected " + enumChoices<T>() + ", got '" + s + "'");
    } else if constexpr (std::is_same_v<T, bool>) {
      std::string s = scalar(node, full_key, "true or false");
      if (s == "true") out = true;
      else if (s == "false") out = false;
      else failAt(node, full_key, "expected true or false, got '" + s + "'");
    } else if constexpr (std::is_integral_v<T>) {
      std::string s = scalar(node, full_key, "an integer");
      long long v = 0;
      std::size_t used = 0;
      try { v = std::stoll(s, &used, 10); } catch (...) { used = 0; }
      if (used != s.size() || s.empty()) failAt(node, full_key, "expected an integer, got '" + s + "'");
      if constexpr (std::is_unsigned_v<T>) {
        if (v < 0) failAt(node, full_key, "expected a non-negative integer, got " + s);
      }
      // Never wrapped into range (4294967297 as a 32-bit integer was 1).
      using L = std::numeric_limits<T>;
      if ((v < 0 && v < static_cast<long long>(L::min())) ||
          (v > 0 && static_cast<unsigned long long>(v) > static_cast<unsigned long long>(L::max())))
        failAt(node, full_key, "expected an integer in [" + std::to_string(L::min()) + ", " + std::to_string(L::max()) +
                                   "], got " + s);
      out = static_cast<T>(v);
    } else if constexpr (std::is_floating_point_v<T>) {
      std::string s = scalar(node, full_key, "a number");
      double v = 0;
      std::size_t used = 0;
      try { v = std::stod(s, &used); } catch (...) { used = 0; }
      if (used != s.size() || s.empty()) failAt(node, full_key, "expected a number, got '" + s + "'");
      if (!std::isfinite(v)) failAt(node, full_key, "expected a finite number, got " + s);
      // std::stod also reads hexadecimal ("0x1F" was 31): config numbers are decimal.
      if (s.find_first_not_of("0123456789+-.eE") != std::string::npos)
        failAt(node, full_key, "expected a decimal number, got '" + s + "'");
      if (std::abs(v) > static_cast<double>(std::numeric_limits<T>::max()))
        failAt(node, full_key, "expected a finite number, got " + s);
      out = static_cast<T>(v);
    } else if constexpr (std::is_same_v<T, std::string>) {
      out = scalar(node, full_key, "a string");
      // Strings reach metrics.json, plots and logs: text, never arbitrary bytes.
      if (const std::size_t bad = detail::firstInvalidUtf8(out); bad != std::string::npos)
        failAt(node, full_key, "expected UTF-8 text, got byte " + detail::hexByte(out[bad]) + " at offset " + std::to_string(bad));
    } else if constexpr (HasRead<T>::value || HasFields<T>::value) {
      if (!node.IsMap()) failAt(node, full_key, "expected a mapping, got " + detail::describe(node));
      Reader sub(node, marks_, full_key);
      if constexpr (HasFields<T>::value) out.fields(sub);
      else out.read(sub);
      sub.finish();
      if constexpr (HasValidate<T>::value) raise(out.validate(), *marks_, full_key);
    } else {
      parseContainer(node, full_key, out);
    }
  }

  template <class T>
  void parseContainer(const YAML::Node& node, const std::string& full_key, std::vector<T>& out) {
    if (!node.IsSequence()) failAt(node, full_key, "expected a list, got " + detail::describe(node));
    out.clear();
    out.resize(node.size());
    for (std::size_t i = 0; i < node.size(); ++i)
      parse(node[i], full_key + "[" + std::to_string(i) + "]", out[i]);
  }

  template <class T>
  void parseContainer(const YAML::Node& node, const std::string& full_key, std::map<std::string, T>& out) {
    if (!node.IsMap()) failAt(node, full_key, "expected a mapping, got " + detail::describe(node));
    out.clear();
    for (auto it = node.begin(); it != node.end(); ++it) {
      const std::string key = it->first.Scalar();
      marks_->line_of_key[full_key + "." + key] = it->first.Mark().line + 1;
      parse(it->second, full_key + "." + key, out[key]);
    }
  }

  template <class T, std::size_t N>
  void parseContainer(const YAML::Node& node, const std::string& full_key, std::array<T, N>& out) {
    if (!node.IsSequence()) failAt(node, full_key, "expected a list, got " + detail::describe(node));
    if (node.size() != N)
      failAt(node, full_key,
             "expected " + std::to_string(N) + " values, got " + std::to_string(node.size()));
    for (std::size_t i = 0; i < N; ++i) parse(node[i], full_key + "[" + std::to_string(i) + "]", out[i]);
  }

  std::string scalar(const YAML::Node& node, const std::string& full_key, const char* expected) const;

  YAML::Node node_;
  std::shared_ptr<detail::Marks> marks_;
  std::string path_;
  std::set<std::string> used_;
};

// Parses a YAML document. Syntax errors become Error with file and line.
// Writes a struct through its field list: every key, in the order of the list; numbers in the
// shortest form that reads back to the same double; optionals only when set.
class Writer {
 public:
  template <class T>
  void required(const std::string& key, const T& value) {
    if constexpr (IsOptional<T>::value) {
      if (value) node_[key] = emit(*value);
    } else {
      node_[key] = emit(value);
    }
  }
  template <class T>
  void optional(const std::string& key, const T& value) {
    if constexpr (IsOptional<T>::value) {
      if (value) node_[key] = emit(*value);
    } else {
      node_[key] = emit(value);
    }
  }
  bool has(const std::string& key) const;  // whether the field list wrote key already
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  const YAML::Node& node() const { return node_; }

  template <class T>
  static YAML::Node emit(const T& v) {
    if constexpr (std::is_enum_v<T> && HasEnumNames<T>::value) {
      return YAML::Node(std::string(enumName(v)));
    } else if constexpr (std::is_same_v<T, bool>) {
      return YAML::Node(v ? "true" : "false");
    } else if constexpr (std::is_integral_v<T>) {
      return YAML::Node(std::to_string(v));
    } else if constexpr (std::is_floating_point_v<T>) {
      return YAML::Node(formatExact(static_cast<double>(v)));
    } else if constexpr (std::is_same_v<T, std::string>) {
      return YAML::Node(v);
    } else if constexpr (HasFields<T>::value) {
      Writer sub;
      const_cast<T&>(v).fields(sub);  // the field list only reads through a Writer
      return sub.node_.size() ? sub.node_ : YAML::Node(YAML::NodeType::Map);
    } else {
      return emitContainer(v);
    }
  }

 private:
  static std::string formatExact(double v);
  template <class T>
  static YAML::Node emitContainer(const std::vector<T>& v) {
    YAML::Node n(YAML::NodeType::Sequence);
    for (const auto& x : v) n.push_back(emit(x));
    return n;
  }
  template <class T, std::size_t N>
  static YAML::Node emitContainer(const std::array<T, N>& v) {
    YAML::Node n(YAML::NodeType::Sequence);
    for (const auto& x : v) n.push_back(emit(x));
    return n;
  }
  template <class T>
  static YAML::Node emitContainer(const std::map<std::string, T>& v) {
    YAML::Node n(YAML::NodeType::Map);
    for (const auto& [k, x] : v) n[k] = emit(x);
    return n;
  }
  YAML::Node node_{YAML::NodeType::Map};
};

// Lists a field list's keys for the parameter reference: the key path, whether it is required, its
// type and its default (the value of a default-constructed struct), nested structs expanded.
struct FieldDoc {
  std::string key;
  bool required = false;
  std::string type;
  std::string default_yaml;  // empty: no default (a required key, an unset optional)
};

class Lister {
 public:
  explicit Lister(std::string prefix = "", std::vector<FieldDoc>* out = nullptr) : prefix_(std::move(prefix)), out_(out ? out : &own_) {}
  template <class T>
  void required(const std::string& key, const T& v) {
    add(key, true, v);
  }
  template <class T>
  void optional(const std::string& key, const T& v) {
    add(key, false, v);
  }
  bool has(const std::string&) const { return true; }  // every branch is listed
  void fail(const std::string&, const std::string&) const {}
  const std::vector<FieldDoc>& docs() const { return *out_; }

  template <class T>
  static std::vector<FieldDoc> list() {
    Lister l;
    T value{};
    value.fields(l);
    return l.docs();
  }

 private:
  template <class T>
  void add(const std::string& key, bool required, const T& v) {
    const std::string full = prefix_ + key;
    for (const auto& d : *out_)
      if (d.key == full) return;  // a key both branches of a field list name
    FieldDoc d{full, required, typeName<T>(), ""};
    if constexpr (!HasFields<T>::value && !IsOptional<T>::value && !IsStructVector<T>::value) {
      const YAML::Node n = Writer::emit(v);
      d.default_yaml = dumpYamlFlow(n);
    }
    out_->push_back(d);
    if constexpr (HasFields<T>::value) {
      Lister sub(full + ".", out_);
      const_cast<T&>(v).fields(sub);
    } else if constexpr (IsOptional<T>::value) {
      if constexpr (HasFields<typename T::value_type>::value) {
        typename T::value_type inner{};
        Lister sub(full + ".", out_);
        inner.fields(sub);
      } else if (v) {
        out_->back().default_yaml = dumpYamlFlow(Writer::emit(*v));
      }
    } else if constexpr (IsStructVector<T>::value) {
      typename T::value_type inner{};
      Lister sub(full + "[].", out_);
      inner.fields(sub);
    }
  }

  template <class T>
  struct IsStructVector : std::false_type {};
  template <class T>
  struct IsStructVector<std::vector<T>> : HasFields<T> {};

  template <class T>
  static std::string typeName() {
    if constexpr (IsOptional<T>::value) return typeName<typename T::value_type>();
    else if constexpr (std::is_enum_v<T> && HasEnumNames<T>::value) {
      std::string s = "one of:";
      for (const auto& n : enumNames(T{})) s += std::string(" ") + n.name;
      return s;
    }
    else if constexpr (std::is_same_v<T, bool>) return "true or false";
    else if constexpr (std::is_integral_v<T>) return "integer";
    else if constexpr (std::is_floating_point_v<T>) return "number";
    else if constexpr (std::is_same_v<T, std::string>) return "string";
    else if constexpr (HasFields<T>::value) return "mapping";
    else return containerName(static_cast<const T*>(nullptr));
  }
  template <class T, std::size_t N>
  static std::string containerName(const std::array<T, N>*) {
    return "list of " + std::to_string(N) + " (" + typeName<T>() + ")";
  }
  template <class T>
  static std::string containerName(const std::vector<T>*) {
    return "list of (" + typeName<T>() + ")";
  }
  template <class T>
  static std::string containerName(const std::map<std::string, T>*) {
    return "mapping of name to (" + typeName<T>() + ")";
  }
  static std::string dumpYamlFlow(const YAML::Node& n);

  std::string prefix_;
  std::vector<FieldDoc> own_;
  std::vector<FieldDoc>* out_;
};

// A field list that branches on the data takes every branch when it is listed for the docs.
template <class A>
constexpr bool listsAll(const A&) {
  return std::is_same_v<A, Lister>;
}
// Whether a section is present: in the file being read, or in the struct being written.
template <class A, class T>
bool present(const A& a, const std::string& key, const std::optional<T>& value) {
  if constexpr (std::is_same_v<A, Reader>) return a.has(key);
  else return value.has_value();
}

// Explicit instantiations of a struct's field list for the reader, the writer and the lister.
#define PHRI_CONFIG_FIELDS(T)                          \
  template void T::fields(::phri::config::Reader&);    \
  template void T::fields(::phri::config::Writer&);    \
  template void T::fields(::phri::config::Lister&);

// A struct with a field list as YAML text (flow style for lists of numbers).
std::string dumpYaml(const YAML::Node& node);
template <class T>
std::string toYaml(const T& value) {
  return dumpYaml(Writer::emit(value));
}

// The largest config, robot or scenario file read (1 MiB).
inline constexpr std::uintmax_t kMaxFileBytes = 1u << 20;
YAML::Node parseFile(const std::string& file);
YAML::Node parseString(const std::string& text, const std::string& name);

// Loads T (which has `void read(Reader&)` and optionally `Issues validate() const`) from
// the root of a document, or from `section` of it.
template <class T>
T loadNode(const YAML::Node& root, const std::string& name) {
  auto marks = std::make_shared<detail::Marks>();
  marks->file = name;
  if (!root.IsMap())  // an empty document has no mark (line 0): it is line 1
    throw Error(name + ":" + std::to_string(std::max(1, root.Mark().line + 1)) +
                ": expected a mapping at the top level, got " +
                (root.IsNull() ? std::string("nothing (an empty document)") : detail::describe(root)));
  T out{};
  Reader reader(root, marks, "");
  if constexpr (HasFields<T>::value) out.fields(reader);
  else out.read(reader);
  reader.finish();
  if constexpr (HasValidate<T>::value) Reader::raise(out.validate(), *marks, "");
  return out;
}

template <class T>
T loadFile(const std::string& file) {
  return loadNode<T>(parseFile(file), file);
}

template <class T>
T loadString(const std::string& text, const std::string& name = "<string>") {
  return loadNode<T>(parseString(text, name), name);
}

// Helpers for validate().
inline void requireThat(Issues& issues, bool ok, std::string key, std::string message) {
  if (!ok) issues.push_back({std::move(key), std::move(message)});
}
std::string formatNumber(double v);

}  // namespace phri::config
