#include "discharge/gas.h"

#include <fstream>
#include <sstream>

#include "core/json_reader.h"
#include "discharge/builtin_gases.h"

namespace glow {

namespace {

// 1 Torr = 101325 / 760 Pa; 1/(cm Torr) = 100 / 133.322 1/(m Pa), and likewise V/(cm Torr).
constexpr double kPascalPerTorr = 101325.0 / 760.0;
constexpr double kPerCmTorrToPerMPa = 100.0 / kPascalPerTorr;

EmissionLine readLine(const Json& value, const std::string& path, const JsonSource& source) {
  if (!value.is_array() || value.size() != 2)
    failAt(source, path, "expected [wavelength_nm, relative_intensity]");
  return {readNumber(value[0], path + "[0]", Range{200.0, 1100.0}, source),
          readNumber(value[1], path + "[1]", Range{0.0, 1e9}, source)};
}

Gas readGas(const std::string& name, const Json& value, const std::string& path,
            const JsonSource& source) {
  ObjectReader reader(value, path, source);
  Gas gas;
  gas.name = name;
  reader.string("description", "");
  reader.string("sources", "");
  gas.townsendA = reader.number("townsend_A_per_cm_torr", -1.0, Range{0.0, 1e3}) * kPerCmTorrToPerMPa;
  gas.townsendB = reader.number("townsend_B_V_per_cm_torr", -1.0, Range{0.0, 1e4}) * kPerCmTorrToPerMPa;
  gas.attachment = reader.number("attachment_per_cm_torr", 0.0, Range{0.0, 1e2}) * kPerCmTorrToPerMPa;
  if (gas.townsendA < 0.0 || gas.townsendB < 0.0)
    reader.fail("", "townsend_A_per_cm_torr and townsend_B_V_per_cm_torr are required");
  const Json& lines = reader.array("lines");
  if (lines.empty()) reader.fail("lines", "a gas needs at least one emission line");
  for (size_t i = 0; i < lines.size(); ++i)
    gas.lines.push_back(readLine(lines[i], reader.pathOf("lines") + "[" + std::to_string(i) + "]", source));
  reader.finish();
  gas.colour = lineSpectrumColour(gas.lines);
  if (gas.colour == Vec3(0.0)) reader.fail("lines", "the lines have no visible intensity");
  return gas;
}

}  // namespace

GasLibrary GasLibrary::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw GlowError(path + ": cannot open the gas data file");
  std::stringstream text;
  text << in.rdbuf();
  return parse(text.str(), path);
}

GasLibrary GasLibrary::parse(const std::string& text, const std::string& sourceName) {
  const JsonSource source{sourceName};
  const Json root = parseJsonText(text, source);
  ObjectReader reader(root, "$", source);
  if (reader.string("format", "") != "glow-gases")
    reader.fail("format", "expected \"glow-gases\"");
  reader.integer("version", 0, Range{1, 1});
  reader.string("colour_matching", "");
  if (!reader.has("gases")) reader.fail("gases", "required: an object of gases by name");
  ObjectReader gases = reader.object("gases");
  GasLibrary library;
  for (auto it = root.at("gases").begin(); it != root.at("gases").end(); ++it) {
    gases.markKnown(it.key());
    library.gases_.push_back(readGas(it.key(), it.value(), gases.pathOf(it.key()), source));
  }
  gases.finish();
  reader.finish();
  if (library.gases_.empty()) reader.fail("gases", "no gas defined");
  return library;
}

const GasLibrary& GasLibrary::builtin() {
  static const GasLibrary library = parse(builtinGasesJson(), "gases.json (built in)");
  return library;
}

const Gas* GasLibrary::tryFind(const std::string& name) const {
  for (const Gas& gas : gases_)
    if (gas.name == name) return &gas;
  return nullptr;
}

const Gas& GasLibrary::find(const std::string& name) const {
  if (const Gas* gas = tryFind(name)) return *gas;
  std::string known;
  for (const Gas& gas : gases_) known += (known.empty() ? "" : ", ") + gas.name;
  throw GlowError("unknown gas \"" + name + "\"; known gases are: " + known);
}

}  // namespace glow
