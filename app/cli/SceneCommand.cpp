// trestle-cli scene --seed N [--mix default | --family NAME] --out scene.obj|ply: a generated,
// labelled bridge scene.

#include "CliCommand.h"

#include "core/mesh/MeshIO.h"
#include "core/sim/BridgeGenerator.h"
#include "core/util/Error.h"

#include <array>
#include <cstdio>

namespace trestle::cli
{
namespace
{

class SceneCommand final : public CliCommand
{
public:
  void setup(CLI::App& app) override
  {
    app.add_option("--seed", seed_, "Seed: the same seed gives the same scene, byte for byte");
    app.add_option("--out", out_,
         "Mesh file: .obj (+ .mtl and the class mapping .classes.txt beside it) or .ply "
         "(face properties class and material)")
      ->required();
    app.add_option("--mix", mix_, "'default' draws from the varied world of bridges (families, "
                   "parapets, abutments, alignments, crossings, surroundings) as `dataset --mix "
                   "default` does; without it, the paper's PSC girder bridges")
      ->check(CLI::IsMember({ "default" }));
    app.add_option("--family", family_, "A bridge of this superstructure family (" +
                     sim::girderTypeNames() + "), the rest of it drawn as --mix does");
    app.add_flag("--quiet,-q", quiet_, "Print nothing but errors");
  }

  int run() override
  {
    const sim::BridgeScene scene =
      sim::generateBridgeScene(sim::BridgeParameters::draw(seed_, !mix_.empty(), family_));
    writeMesh(scene.mesh, out_);
    if (!quiet_)
    {
      std::array<double, 4> area{};
      for (std::size_t f = 0; f < scene.mesh.faceCount(); ++f)
        if (scene.mesh.faceClass()[f] < 4)
          area[scene.mesh.faceClass()[f]] += scene.mesh.faceArea(f);
      std::printf("%s\n", scene.parameters.describe().c_str());
      std::printf("wrote %zu faces, %zu vertices to %s\n", scene.mesh.faceCount(),
        scene.mesh.vertexCount(), out_.c_str());
      std::printf("surface area: background %.0f m², substructure %.0f m², superstructure %.0f "
                  "m², parapet %.0f m²\n",
        area[0], area[1], area[2], area[3]);
    }
    return 0;
  }

private:
  std::uint64_t seed_ = 1;
  std::string out_, mix_, family_;
  bool quiet_ = false;
};

} // namespace

TRESTLE_REGISTER_COMMAND(SceneCommand, "scene");

} // namespace trestle::cli
