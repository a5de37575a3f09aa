// The only file that includes assimp: STL and the formats we do not parse.
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <vector>

#include "gift/core/error.h"
#include "gift/mesh/mesh_io.h"

namespace gift {
namespace detail {

TriangleMesh read_mesh_assimp(const std::string& path, const MeshReadOptions& options) {
  const std::string what = "mesh file '" + path + "'";
  Assimp::Importer importer;
  // Drop normals (STL has one per facet) and everything else but positions
  // before joining, so corners at the same position merge into one vertex.
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS,
                              aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS |
                                  aiComponent_COLORS | aiComponent_TEXCOORDS |
                                  aiComponent_BONEWEIGHTS | aiComponent_ANIMATIONS |
                                  aiComponent_TEXTURES | aiComponent_LIGHTS | aiComponent_CAMERAS |
                                  aiComponent_MATERIALS);
  unsigned flags = aiProcess_RemoveComponent | aiProcess_JoinIdenticalVertices;
  if (options.triangulate) flags |= aiProcess_Triangulate;
  const aiScene* scene = importer.ReadFile(path, flags);
  if (!scene || !scene->mRootNode)
    throw InputError(what, std::string("cannot be read: ") + importer.GetErrorString(),
                     "check the file; supported: .obj .ply .off .stl and other assimp formats");
  std::vector<double> xyz;
  std::vector<int> tri;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    const int base = int(xyz.size() / 3);
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      xyz.push_back(mesh->mVertices[v].x);
      xyz.push_back(mesh->mVertices[v].y);
      xyz.push_back(mesh->mVertices[v].z);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices < 3) continue;  // points and lines are not surface
      if (face.mNumIndices > 3)
        throw InputError(what + " face " + std::to_string(f),
                         "has " + std::to_string(face.mNumIndices) + " corners (not a triangle)",
                         "triangulate the mesh or read it with triangulation on");
      for (int k = 0; k < 3; ++k) tri.push_back(base + int(face.mIndices[k]));
    }
  }
  const int nV = int(xyz.size() / 3), nF = int(tri.size() / 3);
  if (nF == 0)
    throw InputError(what, "has no faces (" + std::to_string(nV) + " vertices)",
                     "a point cloud is not a mesh: reconstruct a surface first");
  TriangleMesh out;
  out.V.resize(nV, 3);
  for (int v = 0; v < nV; ++v) {
    for (int c = 0; c < 3; ++c) out.V(v, c) = xyz[size_t(3 * v + c)];
    if (!options.allow_non_finite && !out.V.row(v).allFinite())
      throw InputError(what + " vertex " + std::to_string(v), "has a NaN or infinite coordinate",
                       "repair or re-export the mesh");
  }
  out.F.resize(nF, 3);
  for (int f = 0; f < nF; ++f)
    for (int c = 0; c < 3; ++c) out.F(f, c) = tri[size_t(3 * f + c)];
  out.name = path;
  return out;
}

}  // namespace detail
}  // namespace gift
