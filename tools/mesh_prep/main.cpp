// namo_mesh_prep: reduce an object mesh (OBJ) to at most one vertex per voxel
// while keeping a vertex in every voxel its surface passes through; see
// voxel_reduce.hpp. Usage:
//   namo_mesh_prep --in chair.obj --out data/meshes/chair_reduced.obj [--voxel 0.5]
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <string>

#include "port/host/obj_mesh.hpp"
#include "tools/mesh_prep/voxel_reduce.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Voxel-reduce an OBJ mesh for hull and contact computation"};
  std::string inPath;
  std::string outPath;
  double voxel = 0.5;
  app.add_option("--in", inPath, "input OBJ")->required();
  app.add_option("--out", outPath, "output OBJ")->required();
  app.add_option("--voxel", voxel, "voxel edge [m]")->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);
  try {
    const namo::port::host::ObjMesh in = namo::port::host::readObjFile(inPath);
    namo::tools::mesh_prep::VoxelReduceStats stats;
    const namo::port::host::ObjMesh out =
        namo::tools::mesh_prep::voxelReduce(in, {voxel}, &stats);
    char comment[256];
    std::snprintf(comment, sizeof comment,
                  "namo_mesh_prep: voxel %.3f m, %zu -> %zu vertices, %zu surface samples", voxel,
                  stats.inputVertices, stats.outputVertices, stats.samplesAdded);
    namo::port::host::writeObjFile(outPath, out, comment);
    std::printf("%s: %zu vertices %zu triangles -> %zu vertices (%zu samples) %zu triangles, "
                "%zu voxels touched\n",
                inPath.c_str(), stats.inputVertices, stats.inputTriangles, stats.outputVertices,
                stats.samplesAdded, stats.outputTriangles, stats.touchedVoxels);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "namo_mesh_prep: %s\n", e.what());
    return 1;
  }
  return 0;
}
