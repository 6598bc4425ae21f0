// The solution as a mesh to walk through in a viewer (MeshLab, Blender, a web glTF viewer):
// radiosity does not depend on where one looks from, so the vertex radiosity (vertex_radiosity.h)
// is the whole answer, and a viewer can show it from anywhere.
#pragma once

#include <string>

#include "tone_map.h"
#include "vertex_radiosity.h"

namespace radiosity {

enum class MeshFormat { Ply, Glb };

// The format `path` asks for by its extension, .ply or .glb in any case; InputError naming
// `option` and the path otherwise, so that a wrong name is refused before the solve.
MeshFormat meshFormatOf(const std::string& option, const std::string& path);

// Binary little-endian PLY: per vertex float x y z, uchar red green blue (tone-mapped as the
// PNG is) and float radiosity_r radiosity_g radiosity_b (W/m^2); per patch one face of 3 or 4
// vertex indices (counter-clockwise from the front).
std::string plyBytes(const VertexMesh& mesh, const ToneMap& tone);

// glTF 2.0 binary (GLB): one triangle mesh (a quad patch cut 0 1 2, 0 2 3) with POSITION,
// COLOR_0 (float, linear: the PNG's colour before its sRGB encoding, which the viewer applies)
// and _RADIOSITY (float, W/m^2, an application-specific attribute), uint32 indices, and an
// unlit material (KHR_materials_unlit): the colours already hold the lighting.
std::string glbBytes(const VertexMesh& mesh, const ToneMap& tone);

// The bytes of `format`.
std::string meshBytes(MeshFormat format, const VertexMesh& mesh, const ToneMap& tone);

}  // namespace radiosity
