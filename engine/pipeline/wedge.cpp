#include "pipeline/wedge.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "io/discharge_preset.h"
#include "io/preset.h"

namespace glow {

namespace {

// Splits at commas outside brackets, braces and quotes.
std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> items;
  std::string item;
  int depth = 0;
  bool quoted = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '\\' && i + 1 < text.size()) item += text[i++];
      else if (c == '"') quoted = false;
    } else if (c == '"') {
      quoted = true;
    } else if (c == '[' || c == '{') {
      ++depth;
    } else if (c == ']' || c == '}') {
      --depth;
    } else if (c == ',' && depth == 0) {
      items.push_back(item);
      item.clear();
      continue;
    }
    item += c;
  }
  items.push_back(item);
  return items;
}

double parseNumber(const std::string& text, const std::string& where) {
  size_t used = 0;
  double x = 0.0;
  try {
    x = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(x))
    throw GlowError(where + ": \"" + text + "\" is not a finite number");
  return x;
}

// lin:A:B:N or log:A:B:N.
std::vector<double> parseRange(const std::string& spec, const std::string& where) {
  std::vector<std::string> parts;
  std::stringstream in(spec);
  for (std::string p; std::getline(in, p, ':');) parts.push_back(p);
  if (parts.size() != 4)
    throw GlowError(where + ": expected " + parts[0] + ":A:B:N (N values from A to B), got \"" + spec + "\"");
  const bool log = parts[0] == "log";
  const double a = parseNumber(parts[1], where), b = parseNumber(parts[2], where);
  const double n = parseNumber(parts[3], where);
  if (n != std::floor(n) || n < 1 || n > 100000)
    throw GlowError(where + ": the count N must be a whole number in [1, 100000], got " + parts[3]);
  if (log && !(a > 0.0 && b > 0.0))
    throw GlowError(where + ": log:A:B:N needs A > 0 and B > 0 (values evenly spaced in log), got " + parts[1] +
                    " and " + parts[2]);
  std::vector<double> values;
  const int count = static_cast<int>(n);
  for (int i = 0; i < count; ++i) {
    const double t = count == 1 ? 0.0 : static_cast<double>(i) / (count - 1);
    // The ends are exactly A and B; in log space 10^(lg A + t (lg B - lg A)), so the decades of
    // log:1e-3:1e3:7 are the doubles nearest to 1e-2, 1e-1, ...
    if (i == 0) values.push_back(a);
    else if (i == count - 1) values.push_back(b);
    else if (log) values.push_back(std::pow(10.0, std::log10(a) + t * (std::log10(b) - std::log10(a))));
    else values.push_back(a + t * (b - a));
  }
  return values;
}

}  // namespace

WedgeAxis parseWedgeAxis(const std::string& vary, const Json& preset) {
  const std::string where = "--vary " + vary;
  const size_t eq = vary.find('=');
  if (eq == std::string::npos || eq == 0)
    throw GlowError(where + ": expected POINTER=VALUES, e.g. --vary /discharge/alpha0=10,30,100 or "
                            "--vary /discharge/alpha0=log:1:1000:7");
  WedgeAxis axis;
  axis.pointer = vary.substr(0, eq);
  axis.spec = vary.substr(eq + 1);
  if (axis.pointer[0] != '/')
    throw GlowError(where + ": \"" + axis.pointer + "\" is not a JSON pointer (it starts with '/', e.g. /discharge/alpha0)");
  if (axis.spec.rfind("lin:", 0) == 0 || axis.spec.rfind("log:", 0) == 0) {
    const Json* current = presetValueAt(preset, axis.pointer);
    const bool integer = current && current->is_number_integer();
    for (double x : parseRange(axis.spec, where)) {
      const Json v = integer ? Json(static_cast<int64_t>(std::llround(x))) : Json(x);
      if (integer && std::find(axis.values.begin(), axis.values.end(), v) != axis.values.end())
        throw GlowError(where + ": " + axis.pointer + " holds integers, and the values rounded to integers repeat " +
                        v.dump() + "; ask for fewer values or a wider range");
      axis.values.push_back(v);
    }
  } else {
    for (const std::string& item : splitList(axis.spec)) axis.values.push_back(parseEditValue(item, where));
  }
  return axis;
}

std::vector<WedgePoint> expandWedge(const std::vector<WedgeAxis>& axes, WedgeCombination combination) {
  if (axes.empty()) throw GlowError("a wedge needs at least one --vary POINTER=VALUES");
  for (size_t a = 0; a < axes.size(); ++a) {
    if (axes[a].values.empty()) throw GlowError("--vary " + axes[a].pointer + ": no values");
    for (size_t b = 0; b < a; ++b)
      if (axes[a].pointer == axes[b].pointer)
        throw GlowError("--vary " + axes[a].pointer + " is given twice; list all its values in one --vary");
  }
  size_t count = 1;
  if (combination == WedgeCombination::Zip) {
    count = axes[0].values.size();
    for (const WedgeAxis& axis : axes)
      if (axis.values.size() != count)
        throw GlowError("--zip pairs the i-th values of every axis, but " + axes[0].pointer + " has " +
                        std::to_string(count) + " values and " + axis.pointer + " has " +
                        std::to_string(axis.values.size()));
  } else {
    for (const WedgeAxis& axis : axes) {
      count *= axis.values.size();
      if (count > 1'000'000) throw GlowError("the wedge has more than 1000000 points; that is not a wedge");
    }
  }
  std::vector<WedgePoint> points(count);
  for (size_t p = 0; p < count; ++p) {
    WedgePoint& point = points[p];
    point.index = p;
    point.coordinates.resize(axes.size());
    size_t rest = p;
    for (size_t a = axes.size(); a-- > 0;) {  // the last axis varies fastest
      const size_t n = axes[a].values.size();
      point.coordinates[a] = combination == WedgeCombination::Zip ? p : rest % n;
      rest /= n;
    }
    for (size_t a = 0; a < axes.size(); ++a)
      point.edits.push_back({axes[a].pointer, axes[a].values[point.coordinates[a]]});
  }
  return points;
}

std::vector<std::string> axisLabels(const std::vector<WedgeAxis>& axes) {
  std::vector<std::vector<std::string>> tokens;
  for (const WedgeAxis& axis : axes) {
    std::vector<std::string> t;
    std::stringstream in(axis.pointer.substr(1));
    for (std::string part; std::getline(in, part, '/');) t.push_back(part);
    tokens.push_back(t);
  }
  auto suffix = [&](size_t a, size_t keys) {
    const auto& t = tokens[a];
    std::string s;
    for (size_t i = t.size() - std::min(keys, t.size()); i < t.size(); ++i) s += (s.empty() ? "" : "/") + t[i];
    return s;
  };
  std::vector<std::string> labels;
  for (size_t a = 0; a < axes.size(); ++a) {
    size_t keys = 1;
    for (;; ++keys) {
      bool unique = true;
      for (size_t b = 0; b < axes.size(); ++b)
        if (b != a && suffix(a, keys) == suffix(b, keys)) unique = false;
      if (unique || keys >= tokens[a].size()) break;
    }
    labels.push_back(suffix(a, keys));
  }
  return labels;
}

std::string formatWedgeValue(const Json& value) {
  if (value.is_string()) return value.get<std::string>();
  if (value.is_number_float()) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", value.get<double>());
    return text;
  }
  return value.dump();
}

std::string pointLabel(const WedgePoint& point, const std::vector<std::string>& labels) {
  std::string out;
  for (size_t a = 0; a < point.edits.size(); ++a)
    out += (a ? "  " : "") + labels[a] + "=" + formatWedgeValue(point.edits[a].value);
  return out;
}

std::string wedgePointFileName(size_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "point-%04zu.exr", index);
  return name;
}

Json strandStageKey(const Scene& scene) {
  const Json preset = presetToJson(scene);
  Json key = {{"meshes", Json::array()}, {"strands", Json::array()}, {"base_dir", scene.base_dir}};
  for (const Json& m : preset["meshes"])
    key["meshes"].push_back({{"source", m["source"]}, {"transform", m["transform"]}, {"strands", m["strands"]}});
  for (const Json& s : preset["strands"]) key["strands"].push_back(s["points"]);
  return key;
}

Json dischargeStageKey(const Scene& scene) {
  Json key = {{"scene", writeDischarge(scene.discharge)}, {"meshes", Json::array()}, {"strands", Json::array()}};
  for (const SceneMesh& m : scene.meshes) key["meshes"].push_back(writeDischargeOverride(m.discharge_override));
  for (const ExplicitStrand& s : scene.strands) key["strands"].push_back(writeDischargeOverride(s.discharge_override));
  return key;
}

std::vector<size_t> wedgeRenderOrder(const std::vector<Scene>& pointScenes) {
  // Rank each key by its first appearance, then sort by (strand rank, discharge rank, index).
  std::map<std::string, size_t> strandRank, dischargeRank;
  std::vector<std::array<size_t, 3>> keys;
  for (size_t p = 0; p < pointScenes.size(); ++p) {
    const size_t s = strandRank.emplace(strandStageKey(pointScenes[p]).dump(), strandRank.size()).first->second;
    const size_t d =
        dischargeRank.emplace(dischargeStageKey(pointScenes[p]).dump(), dischargeRank.size()).first->second;
    keys.push_back({s, d, p});
  }
  std::sort(keys.begin(), keys.end());
  std::vector<size_t> order;
  for (const auto& k : keys) order.push_back(k[2]);
  return order;
}

}  // namespace glow
