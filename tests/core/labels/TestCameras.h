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

/// Camera at (0, 0, distance) looking down -z, 90 degrees vertical field of view.
inline Matrix lookDownZ(double distance, double aspect, double zNear = 1, double zFar = 100)
{
  return multiply(perspective(90, aspect, zNear, zFar), translate(0, 0, -distance));
}

} // namespace trestle::test
