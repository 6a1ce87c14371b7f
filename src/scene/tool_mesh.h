// Loads a tool (the bucket) from a mesh file with assimp: OBJ, STL, glTF, PLY, ...
// Every node that holds meshes is one convex part, named after the node (OBJ: the
// `o name` line); its vertices are moved by the node's transforms into the tool frame
// and joined where they coincide. The same file is what the renderer draws.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "dem/convex_polyhedron.h"

namespace scene {

struct ToolPart {
  std::string name;
  dem::ConvexPolyhedron shape;  // in the tool frame (m)
};

// Throws InputError for a missing or unreadable file, a file without meshes, duplicate
// part names, or a part that is not a closed convex solid (named in the message).
std::vector<ToolPart> load_tool_mesh(const std::filesystem::path& file);

}  // namespace scene
