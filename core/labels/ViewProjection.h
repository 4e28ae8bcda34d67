#pragma once
// The camera as the brush sees it: a 4x4 view-projection matrix from local cloud xyz to clip space
// and the viewport in pixels, mapping points to window coordinates and back.
//
// Conventions (OpenGL's, which VTK's display coordinates share):
// - the matrix is column-major: clip = M * (x, y, z, 1), M(row, col) = m[col * 4 + row]. From a
//   VTK camera: vtkMatrix4x4* vm = camera->GetCompositeProjectionTransformMatrix(aspect, -1, 1);
//   m[c * 4 + r] = vm->GetElement(r, c) (VTK stores row-major), with the cloud's origin folded in
//   when the actors draw local coordinates shifted by it.
// - window coordinates are continuous pixels: x to the right from the left edge, y upwards from
//   the bottom edge; pixel (i, j) covers [i, i + 1) x [j, j + 1) and its centre is (i + .5, j +
//   .5). A Qt widget position (px, py), origin top-left, is topLeftPixelCentre(px, py) (device
//   pixels: multiply by devicePixelRatio first).
// - depth is the window depth in [0, 1] (glDepthRange 0..1), as glReadPixels(GL_DEPTH_COMPONENT)
//   and vtkRenderWindow::GetZbufferData give it, rows from the bottom.

#include <array>
#include <cstdint>

namespace trestle
{

/// A point in window coordinates; `drawn` is false when it lies outside the clip volume (behind
/// the camera, before the near or beyond the far plane, or off the viewport).
struct WindowPoint
{
  double x = 0, y = 0, depth = 0;
  double w = 0; ///< clip w (eye distance under perspective, 1 under an orthographic camera)
  bool drawn = false;
};

class ViewProjection
{
public:
  /// Throws std::invalid_argument for a viewport without pixels or a singular matrix.
  ViewProjection(const std::array<double, 16>& columnMajor, int width, int height);

  int width() const noexcept { return width_; }
  int height() const noexcept { return height_; }
  const std::array<double, 16>& matrix() const noexcept { return m_; }

  WindowPoint project(double x, double y, double z) const noexcept
  {
    const double cx = m_[0] * x + m_[4] * y + m_[8] * z + m_[12];
    const double cy = m_[1] * x + m_[5] * y + m_[9] * z + m_[13];
    const double cz = m_[2] * x + m_[6] * y + m_[10] * z + m_[14];
    const double cw = m_[3] * x + m_[7] * y + m_[11] * z + m_[15];
    WindowPoint p;
    p.w = cw;
    if (!(cw > 0))
      return p;
    const double inv = 1.0 / cw;
    p.x = (cx * inv + 1.0) * halfWidth_;
    p.y = (cy * inv + 1.0) * halfHeight_;
    p.depth = (cz * inv + 1.0) * 0.5;
    p.drawn = p.depth >= 0 && p.depth <= 1 && p.x >= 0 && p.x < width_ && p.y >= 0 && p.y < height_;
    return p;
  }

  /// The local xyz that projects to window (x, y, depth).
  std::array<double, 3> unproject(double x, double y, double depth) const noexcept;

  /// World length of one pixel at clip w = 1 (multiply by a point's w for its footprint there).
  double pixelSizeAtUnitW() const noexcept { return pixelSizeAtUnitW_; }

  /// Window coordinates of the centre of the pixel a top-left-origin widget position names.
  std::array<double, 2> topLeftPixelCentre(int px, int py) const noexcept
  {
    return { px + 0.5, height_ - py - 0.5 };
  }

private:
  std::array<double, 16> m_;
  std::array<double, 16> inverse_;
  int width_, height_;
  double halfWidth_, halfHeight_;
  double pixelSizeAtUnitW_ = 0;
};

} // namespace trestle
