// Stanford PLY 1.0 (http://paulbourke.net/dataformats/ply/): a text header of elements and their
// properties, then the data in ASCII or little/big-endian binary. Glow reads the "vertex"
// element's x, y, z and the "face" element's vertex_indices (or vertex_index) list; every other
// element and property is read past by its declared type.
#include <array>
#include <cmath>
#include <vector>

#include "core/memory_budget.h"
#include "io/mesh_readers/byte_reader.h"
#include "io/mesh_readers/mesh_builder.h"
#include "io/mesh_readers/mesh_readers.h"
#include "io/mesh_readers/text_scanner.h"

namespace glow {

namespace {

enum class Scalar { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

struct ScalarName {
  const char* name;
  Scalar type;
};
constexpr std::array<ScalarName, 16> kScalarNames = {{
    {"char", Scalar::Int8},     {"int8", Scalar::Int8},       {"uchar", Scalar::UInt8},    {"uint8", Scalar::UInt8},
    {"short", Scalar::Int16},   {"int16", Scalar::Int16},     {"ushort", Scalar::UInt16},  {"uint16", Scalar::UInt16},
    {"int", Scalar::Int32},     {"int32", Scalar::Int32},     {"uint", Scalar::UInt32},    {"uint32", Scalar::UInt32},
    {"float", Scalar::Float32}, {"float32", Scalar::Float32}, {"double", Scalar::Float64}, {"float64", Scalar::Float64},
}};

size_t sizeOf(Scalar s) {
  switch (s) {
    case Scalar::Int8: case Scalar::UInt8: return 1;
    case Scalar::Int16: case Scalar::UInt16: return 2;
    case Scalar::Int32: case Scalar::UInt32: case Scalar::Float32: return 4;
    case Scalar::Float64: return 8;
  }
  return 1;
}
bool isInteger(Scalar s) { return s != Scalar::Float32 && s != Scalar::Float64; }

struct Property {
  std::string name;
  Scalar type = Scalar::Float32;
  bool list = false;
  Scalar countType = Scalar::UInt8;  // for a list
};

struct Element {
  std::string name;
  uint64_t count = 0;
  std::vector<Property> properties;
  size_t line = 0;
  // The fewest bytes one element can take: binary, every scalar and list count; ASCII, one
  // digit and one separator per value.
  uint64_t minimumBytes(bool binary) const {
    uint64_t n = 0;
    for (const Property& p : properties) n += binary ? sizeOf(p.list ? p.countType : p.type) : 2;
    return n;
  }
};

enum class Encoding { Ascii, BinaryLittle, BinaryBig };

struct Header {
  Encoding encoding = Encoding::Ascii;
  std::vector<Element> elements;
  size_t dataOffset = 0;
  size_t dataLine = 0;
};

Scalar scalarType(std::string_view word, const TextScanner& at) {
  for (const ScalarName& s : kScalarNames)
    if (word == s.name) return s.type;
  at.fail("unknown PLY type " + quoted(word) + " (allowed: char uchar short ushort int uint float double, or int8 ... float64)");
}

Header parseHeader(std::string_view bytes, const std::string& name) {
  TextScanner at(bytes, name);
  Header h;
  std::string_view line, word;
  if (!at.nextLine(line) || line != "ply") at.fail("a PLY file must start with the line \"ply\"");
  bool haveFormat = false;
  for (;;) {
    if (!at.nextLine(line)) at.fail("the header has no \"end_header\" line");
    std::string_view rest = line;
    if (!nextWord(rest, word)) continue;
    if (word == "end_header") break;
    if (word == "comment" || word == "obj_info") continue;
    if (word == "format") {
      std::string_view kind, version;
      if (!nextWord(rest, kind) || !nextWord(rest, version) || version != "1.0")
        at.fail("expected \"format ascii|binary_little_endian|binary_big_endian 1.0\"");
      if (kind == "ascii") h.encoding = Encoding::Ascii;
      else if (kind == "binary_little_endian") h.encoding = Encoding::BinaryLittle;
      else if (kind == "binary_big_endian") h.encoding = Encoding::BinaryBig;
      else at.fail("unknown PLY format " + quoted(kind));
      haveFormat = true;
    } else if (word == "element") {
      Element e;
      std::string_view elementName, count;
      if (!nextWord(rest, elementName) || !nextWord(rest, count)) at.fail("expected \"element NAME COUNT\"");
      e.name = elementName;
      e.count = static_cast<uint64_t>(parseInteger(count, 0, UINT32_MAX, "element count", at));
      e.line = at.line();
      h.elements.push_back(std::move(e));
    } else if (word == "property") {
      if (h.elements.empty()) at.fail("a property before any element");
      Property p;
      std::string_view type, propertyName;
      if (!nextWord(rest, type)) at.fail("expected \"property TYPE NAME\"");
      if (type == "list") {
        std::string_view countType, itemType;
        if (!nextWord(rest, countType) || !nextWord(rest, itemType)) at.fail("expected \"property list COUNT_TYPE ITEM_TYPE NAME\"");
        p.list = true;
        p.countType = scalarType(countType, at);
        p.type = scalarType(itemType, at);
        if (!isInteger(p.countType)) at.fail("a list's count type must be an integer type, not " + quoted(countType));
      } else {
        p.type = scalarType(type, at);
      }
      if (!nextWord(rest, propertyName)) at.fail("the property has no name");
      p.name = propertyName;
      h.elements.back().properties.push_back(std::move(p));
    } else {
      at.fail("unknown header line " + quoted(line));
    }
  }
  if (!haveFormat) at.fail("the header has no \"format\" line");
  h.dataOffset = at.offset();
  h.dataLine = at.line() + 1;
  return h;
}

// Reads values as doubles from either encoding, so the element walk below is written once.
class ValueSource {
 public:
  ValueSource(const Header& h, std::string_view bytes, const std::string& name)
      : ascii_(h.encoding == Encoding::Ascii),
        text_(bytes.substr(h.dataOffset), name, 0, h.dataLine),
        binary_(bytes.substr(h.dataOffset), name, h.encoding == Encoding::BinaryBig),
        name_(name),
        byteOffset_(h.dataOffset) {}

  double next(Scalar type, const char* what) {
    if (ascii_) {
      const std::string_view token = text_.requireToken(what);
      if (isInteger(type)) return static_cast<double>(parseInteger(token, INT64_MIN, INT64_MAX, what, text_));
      return parseFiniteNumber(token, text_);
    }
    switch (type) {
      case Scalar::Int8: return binary_.read<int8_t>(what);
      case Scalar::UInt8: return binary_.read<uint8_t>(what);
      case Scalar::Int16: return binary_.read<int16_t>(what);
      case Scalar::UInt16: return binary_.read<uint16_t>(what);
      case Scalar::Int32: return binary_.read<int32_t>(what);
      case Scalar::UInt32: return binary_.read<uint32_t>(what);
      case Scalar::Float32: return binary_.read<float>(what);
      case Scalar::Float64: return binary_.read<double>(what);
    }
    return 0.0;
  }
  uint64_t left() const { return ascii_ ? 0 : binary_.remaining(); }

  [[noreturn]] void fail(const std::string& what) const {
    if (ascii_) text_.fail(what);
    throw GlowError(escapeInvalidUtf8(name_) + ": byte " + std::to_string(binary_.offset() + byteOffset_) + ": " + what);
  }

 private:
  bool ascii_;
  TextScanner text_;
  ByteReader binary_;
  std::string name_;
  size_t byteOffset_;
};

int findProperty(const Element& e, const char* name, bool list) {
  for (size_t i = 0; i < e.properties.size(); ++i)
    if (e.properties[i].name == name && e.properties[i].list == list) return static_cast<int>(i);
  return -1;
}

}  // namespace

TriangleMesh parsePly(std::string_view bytes, const std::string& name) {
  const Header h = parseHeader(bytes, name);
  const bool binary = h.encoding != Encoding::Ascii;
  const std::string who = escapeInvalidUtf8(name);

  // Every declared count against the bytes after the header, before anything is allocated.
  uint64_t needed = 0, vertices = 0, faces = 0;
  bool haveVertex = false, haveFace = false;
  for (const Element& e : h.elements) {
    const std::string at = who + ":" + std::to_string(e.line) + ": ";
    if (e.count > 0 && e.properties.empty()) throw GlowError(at + "element " + e.name + " has no properties");
    needed = addBytes(needed, bytesFor(e.count, e.minimumBytes(binary)));
    bool& seen = e.name == "vertex" ? haveVertex : haveFace;
    if (e.name == "vertex" || e.name == "face") {
      if (seen) throw GlowError(at + "a second " + e.name + " element");
      seen = true;
      (e.name == "vertex" ? vertices : faces) = e.count;
    }
  }
  const uint64_t available = bytes.size() - h.dataOffset;
  if (needed > available)
    throw GlowError(who + ": the header's element counts need at least " + std::to_string(needed) + " bytes of data, but the file has " +
                    std::to_string(available) + " after its header");

  MeshBuilder mesh(name);
  mesh.reserve(vertices, faces);
  ValueSource in(h, bytes, name);
  std::vector<uint32_t> corners;
  bool sawVertices = false;
  for (const Element& e : h.elements) {
    const bool isVertex = e.name == "vertex", isFace = e.name == "face";
    const std::array<int, 3> xyz = {findProperty(e, "x", false), findProperty(e, "y", false), findProperty(e, "z", false)};
    int indices = isFace ? findProperty(e, "vertex_indices", true) : -1;
    if (isFace && indices < 0) indices = findProperty(e, "vertex_index", true);
    if (isVertex && (xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0))
      throw GlowError(who + ":" + std::to_string(e.line) + ": the vertex element needs float properties x, y and z");
    if (isFace && indices < 0)
      throw GlowError(who + ":" + std::to_string(e.line) + ": the face element needs a list property vertex_indices");
    if (isFace && !sawVertices && e.count > 0)
      throw GlowError(who + ":" + std::to_string(e.line) + ": the face element comes before the vertex element");
    sawVertices = sawVertices || isVertex;
    if (isFace && !isInteger(e.properties[static_cast<size_t>(indices)].type))
      throw GlowError(who + ":" + std::to_string(e.line) + ": vertex_indices must be an integer list");

    for (uint64_t i = 0; i < e.count; ++i) {
      Vec3 p(0.0);
      corners.clear();
      for (size_t k = 0; k < e.properties.size(); ++k) {
        const Property& prop = e.properties[k];
        if (!prop.list) {
          const double v = in.next(prop.type, "a property value");
          for (int c = 0; c < 3; ++c)
            if (isVertex && xyz[c] == static_cast<int>(k)) {
              if (!std::isfinite(v)) in.fail("vertex " + std::to_string(i) + " has a non-finite coordinate");
              p[c] = v;
            }
          continue;
        }
        const double n = in.next(prop.countType, "a list length");
        if (n < 0.0) in.fail("a list length of " + std::to_string(static_cast<int64_t>(n)));
        const uint64_t count = static_cast<uint64_t>(n);
        if (binary && count > in.left() / sizeOf(prop.type))
          in.fail("a list of " + std::to_string(count) + " values is longer than the rest of the file");
        if (!binary && count > bytes.size() / 2) in.fail("a list of " + std::to_string(count) + " values is longer than the file");
        const bool wanted = isFace && static_cast<int>(k) == indices;
        for (uint64_t j = 0; j < count; ++j) {
          const double idx = in.next(prop.type, "a list value");
          if (!wanted) continue;
          if (idx < 0.0 || idx >= static_cast<double>(vertices))
            in.fail("face " + std::to_string(i) + ": vertex index " + std::to_string(static_cast<int64_t>(idx)) +
                    " is out of range (" + std::to_string(vertices) + " vertices)");
          corners.push_back(static_cast<uint32_t>(idx));
        }
        if (wanted && corners.size() < 3)
          in.fail("face " + std::to_string(i) + " needs at least 3 vertices, it has " + std::to_string(corners.size()));
      }
      if (isVertex) mesh.addVertex(p);
      if (isFace) mesh.addPolygon(corners);
    }
  }
  return mesh.take();
}

}  // namespace glow
