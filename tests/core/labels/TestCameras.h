#pragma once
// Column-major cameras for the brush tests, written out from the OpenGL formulas
// (gluPerspective, glOrtho) so that the expected pixels can be worked out by hand.

#include <array>
#include <cmath>

namespace trestle::test
{

using Matrix = std::array<double, 16>;

inline Matrix multiply(const Matrix& a, const Matrix& b)
{
  Matrix c{};
  for (int col = 0; col < 4; ++col)
    for (int row = 0; row < 4; ++row)
      for (int k = 0; k < 4; ++k)
        c[col * 4 + row] += a[k * 4 + row] * b[col * 4 + k];
  return c;
}

inline Matrix perspective(double fovyDegrees, double aspect, double zNear, double zFar)
{
  const double f = 1.0 / std::tan(fovyDegrees * M_PI / 360.0);
  Matrix m{};
  m[0] = f / aspect;
  m[5] = f;
  m[10] = (zFar + zNear) / (zNear - zFar);
  m[11] = -1;
  m[14] = 2 * zFar * zNear / (zNear - zFar);
  return m;
}

inline Matrix ortho(double left, double right, double bottom, double top, double zNear, double zFar)
{
  Matrix m{};
  m[0] = 2 / (right - left);
  m[5] = 2 / (top - bottom);
  m[10] = -2 / (zFar - zNear);
  m[12] = -(right + left) / (right - left);
  m[13] = -(top + bottom) / (top - bottom);
  m[14] = -(zFar + zNear) / (zFar - zNear);
  m[15] = 1;
  return m;
}

inline Matrix translate(double x, double y, double z)
{
  Matrix m{};
  m[0] = m[5] = m[10] = m[15] = 1;
  m[12] = x;
  m[13] = y;
  m[14] = z;
  return m;
}

/// gluLookAt with z up.
inline Matrix lookAt(const std::array<double, 3>& eye, const std::array<double, 3>& at)
{
  const auto normalise = [](std::array<double, 3> v)
  {
    const double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    return std::array<double, 3>{ v[0] / l, v[1] / l, v[2] / l };
  };
  const auto cross = [](const std::array<double, 3>& a, const std::array<double, 3>& b)
  {
    return std::array<double, 3>{ a[1] * b[2] - a[2] * b[1],
                                  a[2] * b[0] - a[0] * b[2],
                                  a[0] * b[1] - a[1] * b[0] };
  };
  const auto f = normalise({ at[0] - eye[0], at[1] - eye[1], at[2] - eye[2] });
  const auto s = normalise(cross(f, { 0, 0, 1 }));
  const auto u = cross(s, f);
  Matrix m{};
  for (int c = 0; c < 3; ++c)
  {
    m[c * 4 + 0] = s[c];
    m[c * 4 + 1] = u[c];
    m[c * 4 + 2] = -f[c];
  }
  m[12] = -(s[0] * eye[0] + s[1] * eye[1] + s[2] * eye[2]);
  m[13] = -(u[0] * eye[0] + u[1] * eye[1] + u[2] * eye[2]);
  m[14] = f[0] * eye[0] + f[1] * eye[1] + f[2] * eye[2];
  m[15] = 1;
  return m;
}

/// Camera at (0, 0, distance) looking down -z, 90 degrees vertical field of view.
inline Matrix lookDownZ(double distance, double aspect, double zNear = 1, double zFar = 100)
{
  return multiply(perspective(90, aspect, zNear, zFar), translate(0, 0, -distance));
}

} // namespace trestle::test
