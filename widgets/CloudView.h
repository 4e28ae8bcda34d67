#pragma once
// The 3D view of a point cloud: a QVTKOpenGLNativeWidget that draws a bounded number of points
// (the point budget) while the camera moves and the whole cloud once it rests, coloured by RGB,
// intensity, elevation, class or prediction, with optional eye-dome lighting.
//
// Colours: class, prediction and error modes and hiding come from a per-point class id that the
// shader looks up in a palette, so a brush stroke uploads one byte per changed point (the brush
// changes labels in the cloud and calls updateColors for the points it touched); the other modes
// fill an RGBA buffer on the CPU once per mode change. VTK stays behind the pimpl; GUI thread
// only.

#include "core/labels/ClipRegion.h"
#include "core/labels/ViewProjection.h"
#include "widgets/ColorMode.h"

#include <QImage>
#include <QPoint>
#include <QRect>
#include <QWidget>

#include <array>
#include <bitset>
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace trestle
{
class PointCloud;
class ClassSchema;
struct Partition;
class SuperpointIndex;
} // namespace trestle

namespace trestle::widgets
{

enum class StandardView
{
  Top,
  Front,
  Side,
  Iso
};

class CloudView : public QWidget
{
  Q_OBJECT

public:
  /// Call once before constructing the QApplication: VTK needs its own OpenGL surface format.
  static void installSurfaceFormat();

  static constexpr std::size_t kDefaultPointBudget = 1'500'000;

  explicit CloudView(QWidget* parent = nullptr);
  ~CloudView() override;

  /// Shows a cloud (replacing any other), colours it in its default mode and frames it. The view
  /// shares ownership; the cloud's xyz buffer must not be reallocated while it is shown.
  void setCloud(std::shared_ptr<PointCloud> cloud);
  void clearCloud();
  const std::shared_ptr<PointCloud>& cloud() const;
  bool hasCloud() const;

  void setSchema(const ClassSchema& schema);

  bool isColorModeAvailable(ColorMode mode) const;
  ColorMode colorMode() const;
  /// Ignored when the mode is not available for the cloud shown.
  void setColorMode(ColorMode mode);

  /// Recolours the listed points from the cloud's current columns (after their labels changed)
  /// and draws the frame.
  void updateColors(const std::uint32_t* indices, std::size_t count);
  void updateAllColors();
  /// Shows `classId` for the listed points without changing the cloud (a stroke in progress);
  /// updateColors for the same points shows the cloud's labels again. Draws the frame.
  void previewLabels(const std::uint32_t* indices, std::size_t count, std::uint8_t classId);
  /// The class shown for a point (the cloud's, or a preview's).
  std::uint8_t displayedLabel(std::uint32_t point) const;
  /// Colour of a class in the class modes (the schema's; unlabelled grey).
  std::array<std::uint8_t, 3> classColor(std::uint8_t classId) const;
  const ClassSchema& schema() const;

  /// The hierarchy of the cloud shown, for the superpoint and feature colour modes and
  /// flyToSuperpoint; both must outlive their use here (null, null to drop). The index must be
  /// built over that partition.
  void setPartition(const Partition* partition, const SuperpointIndex* index);
  /// Level whose superpoints ColorMode::Superpoints shows (1..L).
  void setSuperpointLevel(int level);
  int superpointLevel() const;

  /// Frames the listed points (their bounding box, keeping the camera direction), with at least
  /// `context` metres of the cloud in view around a small target.
  void flyTo(const std::uint32_t* indices, std::size_t count, double context = 1.0);
  /// Frames one superpoint at `level` >= 1 (needs setPartition); false when unknown.
  bool flyToSuperpoint(int level, std::uint32_t superpoint, double context = 1.0);

  /// The camera as the brush sees it: local xyz -> window coordinates in device pixels.
  ViewProjection viewProjection() const;
  /// Device pixels per widget pixel.
  double devicePixelRatio() const;
  /// Window depths of a rectangle of the last frame (device pixels, lower-left pixel (x, y), rows
  /// from the bottom, as glReadPixels gives them), clamped to the window; empty without a frame.
  std::vector<float> readDepth(int x, int y, int width, int height);
  /// Draws the frame now (whole cloud).
  void redraw();

  /// Hides points by class id (hide/solo); bit i set = class i hidden.
  void setHiddenClasses(const std::bitset<256>& hidden);
  std::bitset<256> hiddenClasses() const;

  /// The clip region in the cloud's local coordinates: points outside are not drawn (or drawn
  /// dimmed, ClipRegion::dimOutside) and the brush never paints them. Its outline is drawn in
  /// the view. A new cloud starts without one.
  void setClipRegion(const ClipRegion& region);
  const ClipRegion& clipRegion() const;
  /// The cloud's bounds in local coordinates (min x, max x, min y, max y, min z, max z).
  std::array<double, 6> localBounds() const;

  /// A cell of the confusion matrix: the points labelled `truth` that the model predicted as
  /// `predicted`.
  struct Cell
  {
    std::uint8_t truth = 0;
    std::uint8_t predicted = 0;
    bool operator==(const Cell& o) const { return truth == o.truth && predicted == o.predicted; }
  };
  /// Shows only the points of one cell (nullopt: every point); the brush paints only what is
  /// shown, so a point repainted out of the cell disappears. Dropped with the cloud.
  void setCellFilter(std::optional<Cell> cell);
  std::optional<Cell> cellFilter() const;
  /// False for points the cell filter leaves out (the point's current label and prediction).
  bool passesCellFilter(std::uint32_t point) const;

  /// The legend of the colour mode (bottom left, shown by default; a Qt overlay, so not in
  /// renderImage) and the orientation gizmo (bottom right, drawn by VTK; off by default): a
  /// click on one of its six axis handles looks along that axis and frames the cloud, a drag
  /// on it turns the camera.
  void setLegendVisible(bool on);
  bool isLegendVisible() const;
  QWidget* legendWidget() const;
  void setOrientationMarkerVisible(bool on);
  bool isOrientationMarkerVisible() const;
  /// Where the gizmo's handle of an axis (0 x, 1 y, 2 z) is drawn, in the coordinates of
  /// renderWidget(); (-1, -1) when the gizmo is hidden.
  QPoint orientationHandlePosition(int axis, bool positive) const;
  /// The square the gizmo takes in renderWidget() (empty when hidden).
  QRect orientationMarkerRect() const;
  /// A left press at `at` (renderWidget() coordinates) is for the gizmo or a clip handle, not
  /// for the brush.
  bool takesPress(const QPoint& at) const;
  /// Where a clip handle is drawn in renderWidget(): 0-5 the faces -x, +x, -y, +y, -z, +z (a
  /// slab: 0 and 1 are its lower and upper plane), 6 the middle; (-1, -1) when there is none.
  QPoint clipHandlePosition(int handle) const;

  /// Points drawn while the camera moves (the whole cloud when it has fewer).
  void setPointBudget(std::size_t budget);
  std::size_t pointBudget() const;
  void setPointSize(double pixels);
  double pointSize() const;
  void setEyeDomeLighting(bool on);
  bool eyeDomeLighting() const;
  /// How long the camera must rest before the whole cloud is drawn.
  void setRestDelay(std::chrono::milliseconds delay);

  void setStandardView(StandardView view);
  void resetView();

  /// Draws the whole cloud now and returns the frame.
  QImage renderImage();
  /// Draws one frame now, of the budget subset or of the whole cloud (benchmarks, tests).
  void renderFrame(bool budget);

  /// Waits until the GPU (or the software rasterizer) has finished the frames issued.
  void finishDrawing();
  /// The OpenGL renderer in use ("llvmpipe ..." under Xvfb), once the window has been drawn.
  QString graphicsDescription() const;

  /// True while the budget subset is drawn (the camera is moving or has not rested yet).
  bool isDrawingBudget() const;
  std::size_t lastDrawnPointCount() const;
  std::chrono::steady_clock::time_point lastDrawIssued() const;
  /// Frames of the cloud drawn so far.
  std::uint64_t frameCount() const;
  /// Colour bytes the last frame uploaded (only blocks holding changed points go up).
  std::size_t lastColorUploadBytes() const;
  /// The VTK render widget (for synthesized input in tests).
  QWidget* renderWidget() const;
  /// Camera direction of projection (for tests).
  std::array<double, 3> viewDirection() const;

Q_SIGNALS:
  void colorModeChanged(trestle::widgets::ColorMode mode);
  /// setHiddenClasses changed which classes are drawn.
  void hiddenClassesChanged();
  /// setClipRegion changed the region.
  void clipRegionChanged();
  /// setCellFilter changed the cell shown (or dropped it).
  void cellFilterChanged();
  void interactionStarted();
  /// The camera rested and the whole cloud was drawn.
  void fullCloudDrawn();

private:
  void startInteraction();
  void endInteraction();
  bool eventFilter(QObject* watched, QEvent* event) override;
  void startClipDrag();
  void clipDragged();
  void endClipDrag();
  /// After a click on the gizmo's handle: the whole cloud framed from the new direction.
  void frameAfterSnap();
  void drawFullCloud();

  struct Internals;
  std::unique_ptr<Internals> d_;
};

} // namespace trestle::widgets
