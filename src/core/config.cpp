#include "lrwalk/core/config.hpp"

#include "lrwalk/core/io.hpp"

#include <yaml-cpp/eventhandler.h>

#include <charconv>
#include <cstdint>
#include <fstream>
#include <map>
#include <sstream>

namespace lrwalk {

bool Range::contains(double x) const {
  if (lo_open ? !(x > lo) : !(x >= lo)) return false;
  if (hi_open ? !(x < hi) : !(x <= hi)) return false;
  return true;
}

std::string Range::describe() const {
  auto num = [](double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  };
  std::string u = unit.empty() ? "" : " " + unit;
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (has_lo && has_hi)
    return std::string(lo_open ? "(" : "[") + num(lo) + ", " + num(hi) + (hi_open ? ")" : "]") + u;
  if (has_lo) return std::string(lo_open ? "> " : ">= ") + num(lo) + u;
  if (has_hi) return std::string(hi_open ? "< " : "<= ") + num(hi) + u;
  return "any value" + u;
}

Range above(double lo, std::string unit) { return Range{lo, INFINITY, true, false, std::move(unit)}; }
Range at_least(double lo, std::string unit) {
  return Range{lo, INFINITY, false, false, std::move(unit)};
}
Range between(double lo, double hi, std::string unit) {
  return Range{lo, hi, false, false, std::move(unit)};
}

namespace detail {
std::string node_text(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing";
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list of " + std::to_string(n.size());
  if (n.IsMap()) return "a map";
  return "?";
}
int node_line(const YAML::Node& n) {
  if (!n.IsDefined()) return 0;
  const YAML::Mark m = n.Mark();
  return m.is_null() ? 0 : m.line + 1;
}
}  // namespace detail

namespace {

// The largest document read, counting every value an alias repeats (a few aliases nested in
// each other can otherwise stand for billions of values).
constexpr std::uint64_t kMaxYamlValues = 1'000'000;

// Checks the structure yaml-cpp does not: walks the parser's events (aliases are not expanded)
// and rejects a map key given twice, a key that is not a plain scalar, and a document that
// stands for too many values. Records whether the document was empty.
class DocumentCheck : public YAML::EventHandler {
 public:
  explicit DocumentCheck(std::string file) : file_(std::move(file)) {}
  bool empty() const { return values_ == 0 || (values_ == 1 && top_null_); }

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t anchor) override {
    if (frames_.empty()) top_null_ = true;
    node(m, nullptr);
    leaf(anchor, 1);
  }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t anchor) override {
    node(m, nullptr);
    const auto it = sizes_.find(anchor);
    leaf(0, it == sizes_.end() ? 1 : it->second);
  }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t anchor,
                const std::string& value) override {
    node(m, &value);
    leaf(anchor, 1);
  }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    node(m, nullptr);
    frames_.push_back({false, true, anchor, 1, {}, {}, 0});
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    node(m, nullptr);
    frames_.push_back({true, true, anchor, 1, {}, {}, 0});
  }
  void OnMapEnd() override { close(); }

 private:
  struct Frame {
    bool map;
    bool at_key;  // a map's next node is a key
    YAML::anchor_t anchor;
    std::uint64_t values;
    std::map<std::string, int> keys;  // key -> 1-based line
    std::string last;                 // the map's key being read
    int items = 0;                    // a list's items so far
  };
  [[noreturn]] void fail(const YAML::Mark& m, const std::string& key, const std::string& expected,
                         const std::string& actual) const {
    throw InputError(file_, m.is_null() ? 0 : m.line + 1, key, expected, actual);
  }
  // the dotted key of the innermost map or list (list items as [i])
  std::string path() const {
    std::string p;
    for (std::size_t k = 0; k + 1 < frames_.size(); ++k) {
      const Frame& f = frames_[k];
      if (f.map) p += (p.empty() ? "" : ".") + f.last;
      else p += "[" + std::to_string(f.items - 1) + "]";
    }
    return p;
  }
  // a node starts: when it is a map key, check it
  void node(const YAML::Mark& m, const std::string* scalar) {
    if (frames_.empty()) return;
    Frame& f = frames_.back();
    if (!f.map) {
      ++f.items;
      return;
    }
    if (f.at_key) {
      if (!scalar)
        fail(m, path(), "a plain key (a name)", "a key that is a list, a map, an alias or empty");
      const auto [it, fresh] = f.keys.emplace(*scalar, m.line + 1);
      if (!fresh)
        fail(m, path().empty() ? *scalar : path() + "." + *scalar,
             "each key once in a map (first given at line " + std::to_string(it->second) + ")",
             "'" + *scalar + "' again");
      f.last = *scalar;
    }
    f.at_key = !f.at_key;
  }
  // a node ends with `values` values (an alias: those of its anchor)
  void leaf(YAML::anchor_t anchor, std::uint64_t values) {
    if (anchor) sizes_[anchor] = values;
    add(values);
  }
  void close() {
    const Frame f = std::move(frames_.back());
    frames_.pop_back();
    if (f.anchor) sizes_[f.anchor] = f.values;
    add(f.values);
  }
  void add(std::uint64_t values) {
    std::uint64_t& total = frames_.empty() ? values_ : frames_.back().values;
    total = values > kMaxYamlValues ? kMaxYamlValues + 1 : total + values;
    if (total > kMaxYamlValues)
      fail(YAML::Mark::null_mark(), "",
           "a document of at most " + std::to_string(kMaxYamlValues) + " values",
           "more (counting the values its aliases repeat)");
  }

  std::string file_;
  std::vector<Frame> frames_;
  std::map<YAML::anchor_t, std::uint64_t> sizes_;
  std::uint64_t values_ = 0;
  bool top_null_ = false;
};

// Exactly one document, its structure checked; then yaml-cpp's tree of it.
YAML::Node parse_one_document(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentCheck check(name);
  if (!parser.HandleNextDocument(check) || check.empty())
    throw InputError(name, 0, "", "a YAML document (a map of keys)",
                     text.find_first_not_of(" \t\r\n") == std::string::npos
                         ? "an empty file"
                         : "no YAML value (an empty document, or text YAML reads as none)");
  DocumentCheck rest(name);
  if (parser.HandleNextDocument(rest))
    throw InputError(name, 0, "", "exactly one YAML document",
                     "more than one (a second one after '---' or '...')");
  return YAML::Load(text);
}

}  // namespace

YamlDoc parse_yaml_text(const std::string& text, const std::string& name) {
  YamlDoc doc;
  doc.file = name;
  try {
    doc.root = parse_one_document(text, name);
  } catch (const YAML::Exception& e) {
    throw InputError(name, e.mark.is_null() ? 0 : e.mark.line + 1, "", "valid YAML", e.msg);
  }
  if (!doc.root.IsMap())
    throw InputError(name, detail::node_line(doc.root), "", "a map of keys at the top level",
                     detail::node_text(doc.root));
  return doc;
}

YamlDoc load_yaml_file(const std::string& path) {
  std::string text;
  if (!read_text_file(path, text)) throw InputError(path + ": cannot open file");
  return parse_yaml_text(text, path);
}

void apply_override(YamlDoc& doc, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set", 0, "", "KEY=VALUE (e.g. integrator.dt=1e-4)", "'" + assignment + "'");
  const std::string key = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  // an explicit null unsets the key (its default applies); anything else is one YAML value
  YAML::Node value;
  const auto from = text.find_first_not_of(" \t"), to = text.find_last_not_of(" \t");
  const std::string bare = from == std::string::npos ? "" : text.substr(from, to - from + 1);
  try {
    if (bare == "~" || bare == "null" || bare == "Null" || bare == "NULL")
      value = YAML::Node(YAML::NodeType::Null);
    else
      value = parse_one_document(text, "--set " + key);
  } catch (const YAML::Exception& e) {
    throw InputError("--set", 0, key, "a YAML value", "'" + text + "' (" + e.msg + ")");
  } catch (const InputError&) {
    // nothing (KEY=), a second document, a key twice: the same words for all
    throw InputError("--set", 0, key, "one YAML value (a number, a name, [a list] or {a: map})",
                     "'" + text + "'");
  }
  // walk the dotted path, creating maps as needed
  std::vector<std::string> parts;
  std::stringstream ks(key);
  for (std::string part; std::getline(ks, part, '.');) {
    if (part.empty()) throw InputError("--set", 0, key, "a dotted key like a.b.c", "'" + key + "'");
    parts.push_back(part);
  }
  // walk the path; a part may index a list element: stages[0]
  YAML::Node node = doc.root;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    std::string name = parts[i];
    int index = -1;
    if (const auto lb = name.find('['); lb != std::string::npos) {
      const auto rb = name.find(']', lb);
      if (rb != name.size() - 1 || rb == lb + 1)
        throw InputError("--set", 0, key, "a key like list[0].field", "'" + key + "'");
      try {
        index = std::stoi(name.substr(lb + 1, rb - lb - 1));
      } catch (const std::exception&) {
        throw InputError("--set", 0, key, "an integer index", "'" + name + "'");
      }
      name = name.substr(0, lb);
    }
    const bool last = i + 1 == parts.size();
    if (index < 0) {
      if (last) {
        node[name] = value;
        break;
      }
      YAML::Node child = node[name];
      if (child.IsDefined() && !child.IsNull() && !child.IsMap())
        throw InputError("--set", 0, key, "'" + name + "' to be a map", detail::node_text(child));
      if (!child.IsDefined() || child.IsNull()) node[name] = YAML::Node(YAML::NodeType::Map);
      node.reset(node[name]);
    } else {
      YAML::Node list = node[name];
      if (!list.IsSequence() || index >= static_cast<int>(list.size()))
        throw InputError("--set", 0, key, "'" + name + "' to be a list with an element " +
                         std::to_string(index), detail::node_text(list));
      if (last) {
        list[index] = value;
        break;
      }
      YAML::Node element = list[index];
      if (!element.IsMap()) throw InputError("--set", 0, key, "a map at " + parts[i], detail::node_text(element));
      node.reset(element);
    }
  }
  doc.overrides.insert(key);
}

YamlReader::YamlReader(const YamlDoc& doc, const YAML::Node& node, std::string prefix)
    : doc_(doc), node_(node), prefix_(std::move(prefix)) {}

bool YamlReader::has(const char* key) const {
  return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull();
}

std::string YamlReader::path(const char* key) const {
  return prefix_.empty() ? std::string(key) : prefix_ + "." + key;
}

void YamlReader::finish() const {
  if (!node_.IsMap()) return;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string k = it->first.as<std::string>();
    if (!seen_.count(k)) {
      std::string known;
      for (const auto& s : seen_) known += (known.empty() ? "" : ", ") + s;
      fail_at(path(k.c_str()), it->first, "one of the known keys (" + known + ")",
              "unknown key '" + k + "'");
    }
  }
}

void YamlReader::fail(const char* key, const std::string& expected,
                      const std::string& actual) const {
  YAML::Node n = node_.IsMap() ? node_[key] : node_;
  fail_at(path(key), n.IsDefined() ? n : node_, expected, actual);
}

void YamlReader::fail_at(const std::string& p, const YAML::Node& n, const std::string& expected,
                         const std::string& actual) const {
  // a key set on the command line is reported as such, not with a file line
  for (const auto& o : doc_.overrides)
    if (p == o || p.rfind(o + ".", 0) == 0 || p.rfind(o + "[", 0) == 0)
      throw InputError("--set " + o, 0, p, expected, actual);
  throw InputError(doc_.file, detail::node_line(n), p, expected, actual);
}

YAML::Node YamlWriter::format_double(double x) {
  YAML::Node n;
  n = lrwalk::format_double(x);  // shortest text that reads back to the same double
  return n;
}

void fail_at_key(const YamlDoc& doc, const std::string& key, const std::string& expected,
                 const std::string& actual) {
  if (doc.overrides.count(key)) throw InputError("--set", 0, key, expected, actual);
  YAML::Node n = doc.root;
  std::size_t from = 0;
  int line = 0;
  while (true) {
    const std::size_t dot = key.find('.', from);
    const std::string k = key.substr(from, dot == std::string::npos ? dot : dot - from);
    if (!n.IsMap() || !n[k].IsDefined()) break;
    n = n[k];
    line = detail::node_line(n);
    if (dot == std::string::npos) break;
    from = dot + 1;
  }
  throw InputError(doc.file, line, key, expected, actual);
}

}  // namespace lrwalk
