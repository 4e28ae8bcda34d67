#include "core/sim/SurfaceSampler.h"

#include "core/io/HugePages.h"
#include "core/sim/Random.h"
#include "core/util/Error.h"
#include "core/util/Parallel.h"
#include "core/util/Progress.h"

#include <cmath>
#include <vector>

namespace trestle::sim
{

PointCloud sampleMesh(const LabelledMesh& mesh, const SamplingOptions& options, Progress* progress)
{
  if (mesh.empty())
    throw Error("cannot sample a mesh without faces");
  const std::size_t faces = mesh.faceCount();
  const std::size_t vertices = mesh.vertexCount();
  for (std::uint32_t v : mesh.triangles())
    if (v >= vertices)
      throw Error("the mesh has a face with a vertex index past its " + std::to_string(vertices) +
        " vertices");

  std::vector<double> area(faces);
  parallelForBlocks(faces, [&](std::size_t b, std::size_t e) {
    for (std::size_t f = b; f < e; ++f)
    {
      const double a = mesh.faceArea(f);
      area[f] = std::isfinite(a) ? a : 0.0;
    }
  });
  double total = 0;
  for (double a : area)
    total += a;
  if (!(total > 0))
    throw Error("the mesh has no surface to sample (every face has zero area)");
  const double density = options.count ? double(*options.count) / total : options.density;
  if (!(density > 0) || !std::isfinite(density))
    throw Error("the sampling density must be a positive number of points per m²");
  const double expected = density * total;
  if (expected > 4.0e9)
    throw Error("sampling would produce " + std::to_string(static_cast<long long>(expected)) +
      " points; lower the density or the count");

  // Pass 1: points per face (deterministic per face), then offsets.
  std::vector<std::uint32_t> count(faces);
  const std::uint64_t seed = mixSeed(options.seed);
  parallelForBlocks(faces, [&](std::size_t b, std::size_t e) {
    for (std::size_t f = b; f < e; ++f)
    {
      const double want = area[f] * density;
      const double whole = std::floor(want);
      FastRandom r(streamSeed(seed, f));
      count[f] = static_cast<std::uint32_t>(whole) + (r.uniform() < want - whole ? 1u : 0u);
    }
  });
  std::vector<std::size_t> offset(faces + 1, 0);
  for (std::size_t f = 0; f < faces; ++f)
    offset[f + 1] = offset[f] + count[f];
  const std::size_t n = offset[faces];
  reportProgress(progress, 0.1);

  PointCloud cloud;
  cloud.resize(n);
  cloud.ensureLabels();
  float* intensity = nullptr;
  if (options.intensity)
    intensity = cloud.addColumn("intensity", ScalarType::Float32).as<float>();
  float* xyz = cloud.xyz();
  std::uint8_t* labels = cloud.labels();
  // Hundreds of MB of fresh columns: huge pages cut the first-touch page faults.
  adviseHugePages(xyz, 3 * n * sizeof(float));
  adviseHugePages(labels, n);
  if (intensity)
    adviseHugePages(intensity, n * sizeof(float));
  const float* pos = mesh.positions().data();
  const std::uint32_t* tri = mesh.triangles().data();
  const std::uint8_t* cls = mesh.faceClass().data();
  const std::uint8_t* mat = mesh.faceMaterial().data();

  // Pass 2: points inside each triangle; the face's own stream continues after pass 1's draw.
  parallelForBlocks(faces, [&](std::size_t b, std::size_t e) {
    for (std::size_t f = b; f < e; ++f)
    {
      const std::uint32_t c = count[f];
      if (!c)
        continue;
      FastRandom r(streamSeed(seed, f));
      r.next();
      const float* A = pos + 3 * std::size_t(tri[3 * f]);
      const float* B = pos + 3 * std::size_t(tri[3 * f + 1]);
      const float* C = pos + 3 * std::size_t(tri[3 * f + 2]);
      const float ux = B[0] - A[0], uy = B[1] - A[1], uz = B[2] - A[2];
      const float vx = C[0] - A[0], vy = C[1] - A[1], vz = C[2] - A[2];
      const std::size_t o = offset[f];
      const float reflect = 255.0f *
        materialReflectivity(static_cast<SurfaceMaterial>(mat[f] < std::uint8_t(SurfaceMaterial::Count) ? mat[f] : 0));
      for (std::uint32_t k = 0; k < c; ++k)
      {
        // Uniform in the parallelogram, folded back into the triangle.
        const std::uint64_t bits = r.next();
        float s = static_cast<float>(bits >> 40) * 0x1.0p-24f;
        float t = static_cast<float>((bits >> 16) & 0xffffff) * 0x1.0p-24f;
        if (s + t > 1.0f)
        {
          s = 1.0f - s;
          t = 1.0f - t;
        }
        float* p = xyz + 3 * (o + k);
        p[0] = A[0] + s * ux + t * vx;
        p[1] = A[1] + s * uy + t * vy;
        p[2] = A[2] + s * uz + t * vz;
        labels[o + k] = cls[f];
        if (intensity)
          intensity[o + k] = reflect;
      }
    }
  }, 4096);
  reportProgress(progress, 1.0);
  cloud.metadata()["synthetic.method"] = "sampling";
  cloud.metadata()["synthetic.density"] = std::to_string(density);
  return cloud;
}

} // namespace trestle::sim
