#pragma once
// The project's own mesh readers, one per format (issue 19: no file can crash them). Each parses
// the bytes of a whole file, already read by io/file_access.h (a regular file, size-bounded), and
// throws GlowError "name:line: what" (text) or "name: byte N: what" (binary) on anything it
// cannot use. Counts in a header are checked against the bytes that are left before anything is
// allocated, and every allocation against the memory budget (mesh_builder.h). Polygons are
// fanned into triangles; non-manifold fans are kept as written.
#include <optional>
#include <string>
#include <string_view>

#include "scene/triangle_mesh.h"

namespace glow {

enum class MeshFormat { Obj, Off, Ply, Stl, Om };

// From the file name's extension, case-insensitive (.obj .off .ply .stl .om).
std::optional<MeshFormat> meshFormatOf(const std::string& path);
inline constexpr const char* kMeshExtensions = ".obj .off .ply .stl .om";

TriangleMesh parseMesh(MeshFormat format, std::string_view bytes, const std::string& name);

TriangleMesh parseObj(std::string_view bytes, const std::string& name);
TriangleMesh parseOff(std::string_view bytes, const std::string& name);
// ASCII, binary_little_endian and binary_big_endian 1.0.
TriangleMesh parsePly(std::string_view bytes, const std::string& name);
// ASCII ("solid ...") and binary; identical corner positions are welded, as OpenMesh does, so the
// surface is connected for the sharpness of MODEL.md section 1.
TriangleMesh parseStl(std::string_view bytes, const std::string& name);
// OpenMesh's own binary format, versions up to 2.2: positions and face topology (the vertex-list
// form before 2.0, the half-edge form since); every other chunk is skipped by its stated size.
TriangleMesh parseOm(std::string_view bytes, const std::string& name);

}  // namespace glow
