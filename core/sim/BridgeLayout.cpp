#include "core/sim/BridgeLayout.h"

#include "core/util/Error.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace trestle::sim
{
namespace
{
constexpr std::uint8_t kSub = 1, kSuper = 2, kBack = 0;

struct FaceBox
{
  double min[3], max[3];
};

FaceBox faceBox(const LabelledMesh& m, std::size_t f)
{
  FaceBox b{};
  for (int k = 0; k < 3; ++k)
  {
    b.min[k] = std::numeric_limits<double>::infinity();
    b.max[k] = -b.min[k];
  }
  for (int v = 0; v < 3; ++v)
  {
    const auto p = m.vertex(m.triangles()[3 * f + v]);
    for (int k = 0; k < 3; ++k)
    {
      b.min[k] = std::min(b.min[k], double(p[k]));
      b.max[k] = std::max(b.max[k], double(p[k]));
    }
  }
  return b;
}
} // namespace

BridgeLayout estimateBridgeLayout(const LabelledMesh& mesh)
{
  const std::size_t n = mesh.faceCount();
  double lo[3] = { 1e300, 1e300, 1e300 }, hi[3] = { -1e300, -1e300, -1e300 };
  std::size_t superFaces = 0;
  for (std::size_t f = 0; f < n; ++f)
    if (mesh.faceClass()[f] == kSuper)
    {
      const FaceBox b = faceBox(mesh, f);
      for (int k = 0; k < 3; ++k)
      {
        lo[k] = std::min(lo[k], b.min[k]);
        hi[k] = std::max(hi[k], b.max[k]);
      }
      ++superFaces;
    }
  if (!superFaces)
    throw Error("the scene has no superstructure faces (class 2), so there is no bridge to fly "
                "along; label the deck and girders or use --mode sampling");
  BridgeLayout L;
  L.alongY = (hi[1] - lo[1]) > (hi[0] - lo[0]);
  const int a = L.alongY ? 1 : 0, c = L.alongY ? 0 : 1;
  L.alongMin = lo[a];
  L.alongMax = hi[a];
  L.acrossMin = lo[c];
  L.acrossMax = hi[c];
  L.bottomZ = lo[2];
  L.topZ = hi[2];

  // Ground: median height of background faces under the bridge footprint; else below the deck.
  std::vector<double> ground;
  for (std::size_t f = 0; f < n; ++f)
    if (mesh.faceClass()[f] == kBack)
    {
      const FaceBox b = faceBox(mesh, f);
      const double ca = 0.5 * (b.min[a] + b.max[a]), cc = 0.5 * (b.min[c] + b.max[c]);
      if (ca > L.alongMin && ca < L.alongMax && cc > L.acrossMin && cc < L.acrossMax &&
        b.max[2] < L.bottomZ && b.max[2] - b.min[2] < 1.0)
        ground.push_back(0.5 * (b.min[2] + b.max[2]));
    }
  if (!ground.empty())
  {
    std::nth_element(ground.begin(), ground.begin() + ground.size() / 2, ground.end());
    L.groundZ = ground[ground.size() / 2];
  }
  else
    L.groundZ = L.bottomZ - 5.0;

  // Substructure units: merge the along-axis extents of substructure faces above ground.
  std::vector<FaceBox> boxes;
  for (std::size_t f = 0; f < n; ++f)
    if (mesh.faceClass()[f] == kSub)
    {
      FaceBox b = faceBox(mesh, f);
      if (b.max[2] > L.groundZ + 0.5)
        boxes.push_back(b);
    }
  std::sort(boxes.begin(), boxes.end(), [a](const FaceBox& x, const FaceBox& y) { return x.min[a] < y.min[a]; });
  for (const FaceBox& b : boxes)
  {
    if (!L.substructure.empty() && b.min[a] <= L.substructure.back().alongMax + 0.3)
    {
      auto& u = L.substructure.back();
      u.alongMax = std::max(u.alongMax, b.max[a]);
      u.acrossMin = std::min(u.acrossMin, b.min[c]);
      u.acrossMax = std::max(u.acrossMax, b.max[c]);
    }
    else
      L.substructure.push_back({ b.min[a], b.max[a], b.min[c], b.max[c], false });
  }
  for (auto& u : L.substructure)
    u.abutment = u.alongMax > L.alongMax - 3.0 || u.alongMin < L.alongMin + 3.0;
  return L;
}

} // namespace trestle::sim
