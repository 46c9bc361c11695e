#include "io/file_access.h"
#include "io/mesh_readers/mesh_readers.h"

namespace glow {

std::optional<MeshFormat> meshFormatOf(const std::string& path) {
  const std::string ext = lowerExtension(path);
  if (ext == ".obj") return MeshFormat::Obj;
  if (ext == ".off") return MeshFormat::Off;
  if (ext == ".ply") return MeshFormat::Ply;
  if (ext == ".stl") return MeshFormat::Stl;
  if (ext == ".om") return MeshFormat::Om;
  return std::nullopt;
}

TriangleMesh parseMesh(MeshFormat format, std::string_view bytes, const std::string& name) {
  switch (format) {
    case MeshFormat::Obj: return parseObj(bytes, name);
    case MeshFormat::Off: return parseOff(bytes, name);
    case MeshFormat::Ply: return parsePly(bytes, name);
    case MeshFormat::Stl: return parseStl(bytes, name);
    case MeshFormat::Om: return parseOm(bytes, name);
  }
  return {};
}

}  // namespace glow
