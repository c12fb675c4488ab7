#include "io/case_file.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <map>
#include <span>
#include <sstream>

#include "io/case_checks.hpp"
#include "mesh/icosphere.hpp"

namespace caps {

CaseError::CaseError(const std::string& what)
    : std::runtime_error([&] {
        std::string s = what;
        std::replace(s.begin(), s.end(), '\n', ' ');
        std::replace(s.begin(), s.end(), '\r', ' ');
        return s;
      }()) {}

LawValues default_law_parameters() {
  LawValues v;
  for (const LawParameter& p : all_law_parameters()) v[std::string(p.name)] = p.default_value;
  return v;
}

namespace {

enum class Bound { any, positive, nonnegative, any_or_centre };

// What a key accepts beyond its type. One table (visit_keys) drives parsing, validation,
// to_toml and case_attributes, so the four can never disagree.
struct Rule {
  Bound bound = Bound::any;
  std::span<const std::string_view> choices = {};
  int lo = std::numeric_limits<int>::min(), hi = std::numeric_limits<int>::max();
  const LawParameter* law = nullptr;  // a membrane-law parameter: its own bounds
};

constexpr std::string_view kTables[] = {"particle", "flow", "fronttrack", "bem", "run"};
constexpr std::string_view kTypes[] = {"capsule", "drop"};
// The law names, from the registry (laws/registry.cpp).
std::span<const std::string_view> law_names() {
  static const std::vector<std::string_view> names = [] {
    std::vector<std::string_view> v;
    for (const auto& l : membrane_laws()) v.push_back(l.name);
    return v;
  }();
  return names;
}
constexpr std::string_view kModes[] = {"transient", "quasi-steady"};
constexpr std::string_view kKernels[] = {"cosine4", "peskin4", "roma3", "bao6"};
constexpr std::string_view kRetractionModes[] = {"both", "spread"};
constexpr std::string_view kBaseAdvection[] = {"implicit", "explicit"};

template <class C, class F>
void visit_keys(C& c, F&& f) {
  constexpr Rule pos{.bound = Bound::positive}, nonneg{.bound = Bound::nonnegative}, any{},
                 centre{.bound = Bound::any_or_centre};
  auto& p = c.particle;
  f("particle", "type", p.type, Rule{.choices = kTypes});
  f("particle", "law", p.law, Rule{.choices = law_names()});
  for (const LawParameter& lp : all_law_parameters())
    f("particle", lp.name, p.law_parameters.find(lp.name)->second, Rule{.law = &lp});
  f("particle", "capillary", p.capillary, pos);
  f("particle", "viscosity_ratio", p.viscosity_ratio, pos);
  f("particle", "mesh_level", p.mesh_level, Rule{.lo = 0, .hi = kMaxMeshLevel});
  f("particle", "radius", p.radius, pos);
  f("particle", "h0", p.h0, any);
  f("particle", "x0", p.x0, centre);
  f("particle", "z0", p.z0, centre);
  f("flow", "wall", c.flow.wall, any);
  f("flow", "shear_rate", c.flow.shear_rate, pos);
  f("flow", "reynolds", c.flow.reynolds, nonneg);
  f("fronttrack", "domain", c.fronttrack.domain, pos);
  f("fronttrack", "cells", c.fronttrack.cells, Rule{.lo = 1});
  f("fronttrack", "dt", c.fronttrack.dt, nonneg);
  f("fronttrack", "cfl", c.fronttrack.cfl, pos);
  f("fronttrack", "safety", c.fronttrack.safety, pos);
  f("fronttrack", "viscous_tolerance", c.fronttrack.viscous_tolerance, pos);
  f("fronttrack", "kernel", c.fronttrack.kernel, Rule{.choices = kKernels});
  f("fronttrack", "retraction", c.fronttrack.retraction, nonneg);
  f("fronttrack", "retraction_mode", c.fronttrack.retraction_mode, Rule{.choices = kRetractionModes});
  f("fronttrack", "base_advection", c.fronttrack.base_advection, Rule{.choices = kBaseAdvection});
  f("bem", "dt", c.bem.dt, nonneg);
  f("bem", "tolerance", c.bem.tolerance, pos);
  f("bem", "continuation", c.bem.continuation, any);
  f("run", "mode", c.run.mode, Rule{.choices = kModes});
  f("run", "heights", c.run.heights, pos);
  f("run", "tolerance", c.run.tolerance, pos);
  f("run", "turns", c.run.turns, Rule{.lo = 0, .hi = 10});
  f("run", "t_end", c.run.t_end, pos);
  f("run", "output_interval", c.run.output_interval, pos);
  f("run", "snapshot_interval", c.run.snapshot_interval, nonneg);
  f("run", "threads", c.run.threads, Rule{.lo = 0});
  f("run", "checkpoint_interval", c.run.checkpoint_interval, pos);
}

bool known_key(std::string_view table, std::string_view key) {
  bool found = false;
  Case probe;
  visit_keys(probe, [&](std::string_view t, std::string_view k, auto&, const Rule&) {
    found = found || (t == table && k == key);
  });
  return found;
}

std::string keys_of(std::string_view table) {
  std::string out;
  Case probe;
  visit_keys(probe, [&](std::string_view t, std::string_view k, auto&, const Rule&) {
    if (t == table) out += (out.empty() ? "" : ", ") + std::string(k);
  });
  return out;
}

std::string join(std::span<const std::string_view> items, bool quoted) {
  std::string out;
  for (auto s : items) {
    out += (out.empty() ? "" : ", ") + std::string(quoted ? "\"" : "") + std::string(s) +
           (quoted ? "\"" : "");
  }
  return out;
}

// ---- text forms: TOML literals, shortest round-trip for doubles ----

std::string real_text(double v) {
  char buf[64];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}
std::string literal(double v) {
  std::string s = real_text(v);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // keep it a TOML float
  return s;
}
std::string literal(int v) { return std::to_string(v); }
std::string literal(bool v) { return v ? "true" : "false"; }
std::string literal(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    out += ch;
  }
  return out + "\"";
}
template <class Seq>
std::string literal(const Seq& seq) {
  std::string out = "[";
  for (const auto& v : seq) out += (out.size() > 1 ? ", " : "") + literal(v);
  return out + "]";
}

// ---- error context: which source (file or override) a key came from ----

struct Ctx {
  std::string source;
  std::map<std::string, std::string> origin;  // "table.key" -> override text

  std::string where(const std::vector<std::string>& keys) const {
    for (const auto& k : keys) {
      if (auto it = origin.find(k); it != origin.end())
        return source + " (override '" + it->second + "')";
    }
    return source;
  }
  [[noreturn]] void fail(const std::string& key, const std::string& reason,
                         const std::vector<std::string>& related = {}) const {
    std::string w = where({key});
    if (w == source) w = where(related);
    throw CaseError(w + ": " + key + ": " + reason);
  }
};

std::string type_name(const toml::node& n) {
  std::ostringstream os;
  os << n.type();
  if (auto s = n.as_string()) os << " \"" << s->get() << "\"";
  return os.str();
}

std::optional<double> as_real(const toml::node& n) {
  if (auto v = n.as_floating_point()) return v->get();
  if (auto i = n.as_integer()) return static_cast<double>(i->get());  // 1 is fine for 1.0
  return std::nullopt;
}

// Empty when v satisfies the bound, else the reason.
std::string check_real(double v, Bound b) {
  if (b == Bound::any_or_centre && std::isnan(v)) return {};  // nan: the solver's centre
  if (!std::isfinite(v)) return "must be finite (got " + real_text(v) + ")";
  if (b == Bound::positive && !(v > 0)) return "must be > 0 (got " + real_text(v) + ")";
  if (b == Bound::nonnegative && v < 0) return "must be >= 0 (got " + real_text(v) + ")";
  return {};
}

std::string check_int(const toml::node& n, const Rule& r, int& out) {
  auto i = n.as_integer();
  if (!i) return "expected an integer, got " + type_name(n);
  const long long v = i->get();
  if (v < r.lo || v > r.hi) {
    if (r.hi == std::numeric_limits<int>::max())
      return "must be >= " + std::to_string(r.lo) + " (got " + std::to_string(v) + ")";
    return "must be in " + std::to_string(r.lo) + ".." + std::to_string(r.hi) + " (got " +
           std::to_string(v) + ")";
  }
  out = static_cast<int>(v);
  return {};
}

std::string check_element_real(const toml::node& n, Bound b, double& out) {
  auto v = as_real(n);
  if (!v) return "expected a number, got " + type_name(n);
  out = *v;
  return check_real(*v, b);
}

void read(double& out, const toml::node& n, const Rule& r, const std::string& key,
          const Ctx& ctx) {
  if (auto e = check_element_real(n, r.bound, out); !e.empty()) ctx.fail(key, e);
  if (r.law)
    if (auto e = check_law_parameter(*r.law, out); !e.empty()) ctx.fail(key, e);
}
void read(int& out, const toml::node& n, const Rule& r, const std::string& key, const Ctx& ctx) {
  if (auto e = check_int(n, r, out); !e.empty()) ctx.fail(key, e);
}
void read(bool& out, const toml::node& n, const Rule&, const std::string& key, const Ctx& ctx) {
  auto b = n.as_boolean();
  if (!b) ctx.fail(key, "expected true or false, got " + type_name(n));
  out = b->get();
}
void read(std::string& out, const toml::node& n, const Rule& r, const std::string& key,
          const Ctx& ctx) {
  auto s = n.as_string();
  if (!s) ctx.fail(key, "expected a string, got " + type_name(n));
  if (!r.choices.empty() &&
      std::find(r.choices.begin(), r.choices.end(), s->get()) == r.choices.end())
    ctx.fail(key, "must be one of " + join(r.choices, true) + " (got \"" + s->get() + "\")");
  out = s->get();
}
template <class Store>
void read_array(const toml::node& n, const std::string& key, const Ctx& ctx, std::size_t need,
                Store&& store) {
  auto a = n.as_array();
  if (!a) ctx.fail(key, "expected an array, got " + type_name(n));
  if (need && a->size() != need)
    ctx.fail(key, "expected " + std::to_string(need) + " entries (got " +
                      std::to_string(a->size()) + ")");
  for (std::size_t i = 0; i < a->size(); ++i) {
    if (auto e = store(i, (*a)[i]); !e.empty())
      ctx.fail(key, "entry " + std::to_string(i) + ": " + e);
  }
}
void read(std::array<double, 3>& out, const toml::node& n, const Rule& r, const std::string& key,
          const Ctx& ctx) {
  read_array(n, key, ctx, 3, [&](std::size_t i, const toml::node& e) {
    return check_element_real(e, r.bound, out[i]);
  });
}
void read(std::array<int, 3>& out, const toml::node& n, const Rule& r, const std::string& key,
          const Ctx& ctx) {
  read_array(n, key, ctx, 3,
                  [&](std::size_t i, const toml::node& e) { return check_int(e, r, out[i]); });
}
void read(std::vector<double>& out, const toml::node& n, const Rule& r, const std::string& key,
          const Ctx& ctx) {
  out.assign(n.is_array() ? n.as_array()->size() : 0, 0.0);
  read_array(n, key, ctx, 0, [&](std::size_t i, const toml::node& e) {
    return check_element_real(e, r.bound, out[i]);
  });
}

// Checks that involve more than one key.
void cross_validate(const Case& c, const Ctx& ctx) {
  const double a = c.particle.radius;
  if (c.flow.wall && !(c.particle.h0 > a))
    ctx.fail("particle.h0",
             "must be > particle.radius = " + real_text(a) +
                 " when flow.wall = true, else the particle starts touching the wall (got " +
                 real_text(c.particle.h0) + ")",
             {"particle.radius", "flow.wall"});
  if (c.quasi_steady()) {
    if (c.run.heights.empty())
      ctx.fail("run.heights", "must not be empty when run.mode = \"quasi-steady\"", {"run.mode"});
    for (std::size_t i = 0; i < c.run.heights.size(); ++i) {
      if (c.flow.wall && !(c.run.heights[i] > a))
        ctx.fail("run.heights",
                 "entry " + std::to_string(i) + " must be > particle.radius = " + real_text(a) +
                     " when flow.wall = true (got " + real_text(c.run.heights[i]) + ")",
                 {"particle.radius", "flow.wall", "run.mode"});
    }
  }
  if (const auto issue = find_bound_violation(c))  // io/case_checks.hpp
    ctx.fail(issue->key, issue->reason, issue->related);
}

Case build(const toml::table& root, const Ctx& ctx) {
  Case c;
  for (auto&& [tkey, tnode] : root) {
    const std::string table(tkey.str());
    if (std::find(std::begin(kTables), std::end(kTables), table) == std::end(kTables)) {
      ctx.fail(table, std::string(tnode.is_table() ? "unknown table" : "unknown top-level key") +
                          " (tables: " + join(kTables, false) + ")");
    }
    const toml::table* t = tnode.as_table();
    if (!t) ctx.fail(table, "expected a table, got " + type_name(tnode));
    for (auto&& [k, v] : *t) {
      const std::string key = table + "." + std::string(k.str());
      bool found = false;
      visit_keys(c, [&](std::string_view tt, std::string_view kk, auto& field, const Rule& r) {
        if (tt == table && kk == k.str()) {
          found = true;
          read(field, v, r, key, ctx);
        }
      });
      if (!found) ctx.fail(key, "unknown key (" + table + " keys: " + keys_of(table) + ")");
    }
  }
  cross_validate(c, ctx);
  return c;
}

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string_view::npos) return {};
  return std::string(s.substr(b, s.find_last_not_of(" \t") - b + 1));
}

// Puts one "table.key=value" into the parsed document, recording where it came from.
void apply_override(toml::table& root, const std::string& ov, Ctx& ctx) {
  const std::string where = ctx.source + " (override '" + ov + "')";
  const auto eq = ov.find('=');
  const std::string key = trim(std::string_view(ov).substr(0, eq));
  const auto dot = key.find('.');
  if (eq == std::string::npos || dot == std::string::npos || dot == 0 || dot + 1 == key.size() ||
      key.find('.', dot + 1) != std::string::npos)
    throw CaseError(where + ": " + key + ": expected table.key=value");
  const std::string table = key.substr(0, dot), name = key.substr(dot + 1);
  if (std::find(std::begin(kTables), std::end(kTables), table) == std::end(kTables))
    throw CaseError(where + ": " + key + ": unknown table (tables: " + join(kTables, false) + ")");
  if (!known_key(table, name))
    throw CaseError(where + ": " + key + ": unknown key (" + table + " keys: " + keys_of(table) +
                    ")");

  const std::string text = trim(std::string_view(ov).substr(eq + 1));
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + text);
  } catch (const toml::parse_error& e) {
    // A bare word (run.mode=quasi-steady) is a string; anything that looks like TOML must parse.
    if (text.empty() || std::string_view("[{\"'").find(text[0]) != std::string_view::npos)
      throw CaseError(where + ": " + key + ": cannot parse value: " +
                      std::string(e.description()));
    parsed.insert("v", text);
  }
  if (parsed.size() != 1 || !parsed.contains("v"))
    throw CaseError(where + ": " + key + ": cannot parse value");

  if (!root.contains(table)) root.insert(table, toml::table{});
  toml::table* t = root[table].as_table();
  if (!t) throw CaseError(ctx.source + ": " + table + ": expected a table");
  t->insert_or_assign(name, std::move(*parsed.get("v")));
  ctx.origin[key] = ov;
}

}  // namespace

Case parse_case(std::string_view toml_text, const std::string& source_name,
                const std::vector<std::string>& overrides) {
  Ctx ctx{source_name, {}};
  toml::table root;
  try {
    root = toml::parse(toml_text, source_name);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw CaseError(source_name + ":" + std::to_string(b.line) + ":" + std::to_string(b.column) +
                    ": parse error: " + std::string(e.description()));
  }
  for (const auto& ov : overrides) apply_override(root, ov, ctx);
  return build(root, ctx);
}

Case load_case(const std::string& path, const std::vector<std::string>& overrides) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw CaseError(path + ": is a directory, not a case file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CaseError(path + ": cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_case(text.str(), path, overrides);
}

std::vector<std::pair<std::string, std::string>> case_attributes(const Case& c) {
  std::vector<std::pair<std::string, std::string>> out;
  visit_keys(c, [&](std::string_view t, std::string_view k, const auto& field, const Rule&) {
    std::string text;
    if constexpr (std::is_same_v<std::decay_t<decltype(field)>, std::string>)
      text = field;  // plain text, no TOML quotes
    else
      text = literal(field);
    out.emplace_back(std::string(t) + "." + std::string(k), std::move(text));
  });
  return out;
}

std::string to_toml(const Case& c) {
  std::string out, table;
  visit_keys(c, [&](std::string_view t, std::string_view k, const auto& field, const Rule&) {
    if (t != table) {
      out += (table.empty() ? "[" : "\n[") + std::string(t) + "]\n";
      table = t;
    }
    out += std::string(k) + " = " + literal(field) + "\n";
  });
  return out;
}

}  // namespace caps
