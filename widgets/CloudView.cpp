#include "widgets/CloudView.h"

#include "core/cloud/ClassSchema.h"
#include "core/cloud/PointCloud.h"
#include "core/labels/SuperpointIndex.h"
#include "core/partition/Partition.h"
#include "widgets/BudgetSample.h"
#include "widgets/PointCloudMapper.h"
#include "widgets/PointColorizer.h"
#include "widgets/ViewLegend.h"

#include <QMouseEvent>
#include <QStringList>
#include <QSurfaceFormat>
#include <QTimer>
#include <QVBoxLayout>
#include <QVTKOpenGLNativeWidget.h>

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkBoxRepresentation.h>
#include <vtkBoxWidget2.h>
#include <vtkCamera.h>
#include <vtkCameraOrientationRepresentation.h>
#include <vtkCameraOrientationWidget.h>
#include <vtkPropCollection.h>
#include <vtkTransform.h>
#include <vtkCommand.h>
#include <vtkEDLShading.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLRenderer.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderer.h>
#include <vtkRenderWindowInteractor.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace trestle::widgets
{
namespace
{
/// Trackball camera without VTK's single-letter keys ('3' stereo, 'w' wireframe, 'e' exit ...):
/// the window's menus own the keyboard.
class CameraStyle : public vtkInteractorStyleTrackballCamera
{
public:
  static CameraStyle* New();
  vtkTypeMacro(CameraStyle, vtkInteractorStyleTrackballCamera)
  void OnChar() override {}
};
vtkStandardNewMacro(CameraStyle);
} // namespace

struct CloudView::Internals
{
  QVTKOpenGLNativeWidget* vtkWidget = nullptr;
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkOpenGLRenderer> renderer;
  vtkNew<vtkActor> actor;
  vtkNew<PointCloudMapper> mapper;
  vtkNew<CameraStyle> style;
  vtkNew<vtkRenderStepsPass> basicPasses;
  vtkNew<vtkEDLShading> edl;
  QTimer restTimer;
  // The clip region's outline: the box's twelve edges (a slab: the cloud's xy extent between
  // its planes).
  vtkNew<vtkPoints> outlinePoints;
  vtkNew<vtkPolyData> outline;
  vtkNew<vtkPolyDataMapper> outlineMapper;
  vtkNew<vtkActor> outlineActor;
  vtkNew<vtkRenderer> overlayRenderer;
  // The orientation gizmo: a click on an axis handle looks along that axis, a drag turns the
  // camera.
  vtkNew<vtkCameraOrientationWidget> marker;
  std::optional<QPoint> markerPress;
  // Handles to drag the clip's faces (and its centre, to move a box).
  vtkNew<vtkBoxWidget2> clipHandles;
  vtkNew<vtkBoxRepresentation> clipRep;
  bool clipDragging = false;
  ViewLegend* legend = nullptr;
  ClipRegion clip;
  std::optional<CloudView::Cell> cell;
  double bounds[6] = { 0, 0, 0, 0, 0, 0 };

  std::shared_ptr<PointCloud> cloud;
  ClassSchema schema = ClassSchema::bridge4();
  std::unique_ptr<PointColorizer> colorizer;
  ColorMode mode = ColorMode::Elevation;
  std::bitset<256> hidden;
  std::size_t budget = kDefaultPointBudget;
  bool eyeDome = true;
  const Partition* partition = nullptr;
  const SuperpointIndex* index = nullptr;
  int superpointLevel = 1;

  /// Class modes are drawn from the label buffer by the shader; the others from RGBA.
  static PointCloudMapper::ColorSource sourceFor(ColorMode mode)
  {
    switch (mode)
    {
      case ColorMode::Class:
        return PointCloudMapper::ColorSource::Label;
      case ColorMode::Prediction:
        return PointCloudMapper::ColorSource::Prediction;
      case ColorMode::Error:
        return PointCloudMapper::ColorSource::Error;
      default:
        return PointCloudMapper::ColorSource::Rgba;
    }
  }

  void uploadPalette()
  {
    std::uint8_t rgba[4 * 256];
    for (int id = 0; id < 256; ++id)
    {
      const auto color = colorizer ? colorizer->classColor(static_cast<std::uint8_t>(id))
                                   : std::array<std::uint8_t, 3>{ 150, 150, 150 };
      std::copy(color.begin(), color.end(), rgba + 4 * id);
      rgba[4 * id + 3] = hidden[static_cast<std::size_t>(id)] ? 0 : 255;
    }
    mapper->SetPalette(rgba);
  }

  /// The cloud's labels (255 without a class column) into the mapper's label buffer.
  void copyAllLabels()
  {
    std::uint8_t* shown = mapper->GetLabels();
    if (cloud && cloud->hasLabels())
      std::copy(cloud->labels(), cloud->labels() + cloud->size(), shown);
    else if (cloud)
      std::fill(shown, shown + cloud->size(), kUnlabelled);
    mapper->MarkAllLabelsModified();
  }

  void refreshLegend()
  {
    if (colorizer && cloud)
      legend->show(*colorizer, mode, schema, cloud->origin()[2]);
    else
      legend->clear();
  }

  void updateOutline()
  {
    double lo[3], hi[3];
    bool drawn = true;
    if (clip.shape == ClipRegion::Shape::Box)
      for (int a = 0; a < 3; ++a)
        lo[a] = clip.boxMin[a], hi[a] = clip.boxMax[a];
    else if (clip.shape == ClipRegion::Shape::Slab)
    {
      // The planes across the cloud: exact for a horizontal slab, the one the view makes.
      for (int a = 0; a < 2; ++a)
        lo[a] = bounds[2 * a], hi[a] = bounds[2 * a + 1];
      lo[2] = clip.slabMin, hi[2] = clip.slabMax;
      drawn = std::abs(clip.normal[2]) > 0.999;
    }
    else
      drawn = false;
    outlineActor->SetVisibility(drawn && cloud);
    placeClipHandles(cloud != nullptr);
    if (!drawn)
      return;
    for (int c = 0; c < 8; ++c)
      outlinePoints->SetPoint(c, (c & 1) ? hi[0] : lo[0], (c & 2) ? hi[1] : lo[1],
        (c & 4) ? hi[2] : lo[2]);
    outlinePoints->Modified();
    outline->Modified();
  }

  /// The handles on the clip's faces, unless the user is dragging one (the drag moves them
  /// itself). A box has a handle on each face and one in the middle; a slab is drawn as a box
  /// in VTK's two-plane mode, turned so that its planes are the slab's, with a handle on each
  /// plane and one in the middle.
  void placeClipHandles(bool shown)
  {
    if (clipDragging)
      return;
    if (!shown || !clip.active())
    {
      clipHandles->SetEnabled(0);
      return;
    }
    vtkNew<vtkTransform> turn; // local x along the slab's normal; identity for a box
    double b[6];
    if (clip.shape == ClipRegion::Shape::Box)
    {
      for (int a = 0; a < 3; ++a)
        b[2 * a] = clip.boxMin[a], b[2 * a + 1] = clip.boxMax[a];
      clipRep->SetTwoPlaneMode(false);
    }
    else
    {
      const auto frame = slabFrame(clip.normal);
      double m[16] = { 0 };
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
          m[4 * r + c] = frame[c][r];
      m[15] = 1;
      turn->SetMatrix(m);
      // Across the slab: the cloud's bounding box seen along the two other frame axes.
      b[0] = clip.slabMin, b[1] = clip.slabMax;
      for (int a = 1; a < 3; ++a)
      {
        b[2 * a] = std::numeric_limits<double>::max(), b[2 * a + 1] = -b[2 * a];
        for (int corner = 0; corner < 8; ++corner)
        {
          const double x = bounds[corner & 1], y = bounds[2 + ((corner >> 1) & 1)],
                       z = bounds[4 + ((corner >> 2) & 1)];
          const double d = frame[a][0] * x + frame[a][1] * y + frame[a][2] * z;
          b[2 * a] = std::min(b[2 * a], d), b[2 * a + 1] = std::max(b[2 * a + 1], d);
        }
      }
      clipRep->SetTwoPlaneMode(true);
    }
    for (int a = 0; a < 3; ++a) // a flat box would leave its faces' handles on one another
      if (b[2 * a + 1] - b[2 * a] < 1e-3)
        b[2 * a + 1] = b[2 * a] + 1e-3;
    clipRep->PlaceWidget(b);
    clipRep->SetTransform(turn);
    clipHandles->SetEnabled(1);
  }

  /// The slab's normal and two unit vectors across it (a right-handed frame).
  static std::array<std::array<double, 3>, 3> slabFrame(const std::array<double, 3>& normal)
  {
    const std::array<double, 3>& n = normal;
    std::array<double, 3> u = std::abs(n[2]) < 0.9 ? std::array<double, 3>{ -n[1], n[0], 0 }
                                                   : std::array<double, 3>{ 0, n[2], -n[1] };
    const double un = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    for (double& c : u)
      c /= un;
    const std::array<double, 3> v{ n[1] * u[2] - n[2] * u[1], n[2] * u[0] - n[0] * u[2],
      n[0] * u[1] - n[1] * u[0] };
    return { n, u, v };
  }

  /// The clip the handles now show (the hexahedron's corners and face centres, in world
  /// coordinates): a box's corners, or a slab's two planes.
  ClipRegion clipFromHandles() const
  {
    vtkNew<vtkPolyData> hex;
    clipRep->GetPolyData(hex);
    ClipRegion region = clip;
    vtkPoints* p = hex->GetPoints();
    if (clip.shape == ClipRegion::Shape::Box)
    {
      for (int a = 0; a < 3; ++a)
        region.boxMin[a] = std::numeric_limits<double>::max(), region.boxMax[a] = -region.boxMin[a];
      for (vtkIdType c = 0; c < 8; ++c)
        for (int a = 0; a < 3; ++a)
        {
          region.boxMin[a] = std::min(region.boxMin[a], p->GetPoint(c)[a]);
          region.boxMax[a] = std::max(region.boxMax[a], p->GetPoint(c)[a]);
        }
    }
    else
    {
      // Points 8 and 9 are the centres of the -x and +x faces: the slab's planes.
      double lo[3], hi[3];
      p->GetPoint(8, lo);
      p->GetPoint(9, hi);
      region.slabMin = clip.normal[0] * lo[0] + clip.normal[1] * lo[1] + clip.normal[2] * lo[2];
      region.slabMax = clip.normal[0] * hi[0] + clip.normal[1] * hi[1] + clip.normal[2] * hi[2];
      if (region.slabMin > region.slabMax)
        std::swap(region.slabMin, region.slabMax);
    }
    return region;
  }

  /// Fills the RGBA buffer for the current mode when it needs one.
  void applyMode()
  {
    const auto source = sourceFor(mode);
    mapper->SetColorSource(source);
    if (source == PointCloudMapper::ColorSource::Rgba && colorizer)
    {
      colorizer->colorizeAll(mapper->GetColors());
      mapper->MarkAllColorsModified();
    }
  }
};

void CloudView::installSurfaceFormat()
{
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
}

CloudView::CloudView(QWidget* parent)
  : QWidget(parent)
  , d_(std::make_unique<Internals>())
{
  d_->vtkWidget = new QVTKOpenGLNativeWidget(this);
  d_->vtkWidget->setRenderWindow(d_->window);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(d_->vtkWidget);

  // Multisampling buys nothing for square points and costs every frame on software GL.
  d_->window->SetMultiSamples(0);
  d_->window->AddRenderer(d_->renderer);
  d_->renderer->GradientBackgroundOn();
  d_->renderer->SetBackground(0.05, 0.06, 0.08);
  d_->renderer->SetBackground2(0.24, 0.26, 0.31);
  d_->actor->SetMapper(d_->mapper);
  d_->renderer->AddActor(d_->actor);
  d_->outlinePoints->SetNumberOfPoints(8);
  {
    vtkNew<vtkCellArray> lines;
    for (int c = 0; c < 8; ++c)
      for (int bit : { 1, 2, 4 })
        if (!(c & bit))
        {
          const vtkIdType edge[2] = { c, c | bit };
          lines->InsertNextCell(2, edge);
        }
    d_->outline->SetPoints(d_->outlinePoints);
    d_->outline->SetLines(lines);
  }
  d_->outlineMapper->SetInputData(d_->outline);
  d_->outlineActor->SetMapper(d_->outlineMapper);
  d_->outlineActor->GetProperty()->SetColor(1.0, 0.85, 0.2);
  d_->outlineActor->GetProperty()->SetLineWidth(2);
  d_->outlineActor->SetVisibility(false);
  d_->outlineActor->SetPickable(false);
  // On a layer of its own: eye-dome lighting would shade the thin lines black.
  d_->window->SetNumberOfLayers(2);
  d_->overlayRenderer->SetLayer(1);
  d_->overlayRenderer->InteractiveOff();
  // The brush reads the frame's depth: the overlay must not clear it.
  d_->overlayRenderer->PreserveDepthBufferOn();
  d_->overlayRenderer->SetActiveCamera(d_->renderer->GetActiveCamera());
  d_->overlayRenderer->AddActor(d_->outlineActor);
  d_->window->AddRenderer(d_->overlayRenderer);
  d_->edl->SetDelegatePass(d_->basicPasses);
  d_->renderer->SetPass(d_->edl);

  d_->window->GetInteractor()->SetInteractorStyle(d_->style);
  d_->style->AddObserver(vtkCommand::StartInteractionEvent, this, &CloudView::startInteraction);
  d_->style->AddObserver(vtkCommand::EndInteractionEvent, this, &CloudView::endInteraction);

  d_->marker->SetParentRenderer(d_->renderer);
  d_->marker->AnimateOff(); // an animation would draw twenty budget frames for one click
  d_->marker->CreateDefaultRepresentation();
  if (auto* rep = vtkCameraOrientationRepresentation::SafeDownCast(d_->marker->GetRepresentation()))
  {
    rep->AnchorToLowerRight();
    rep->SetSize(110, 110);
  }
  // VTK 9.1 fits the gizmo's square only when the window is resized; fit it before every frame
  // (a few multiplications), so it is in its corner from the first one.
  d_->window->AddObserver(vtkCommand::StartEvent, d_->marker.GetPointer(),
    &vtkCameraOrientationWidget::SquareResize);
  d_->clipRep->SetPlaceFactor(1.0);
  d_->clipRep->OutlineCursorWiresOff();
  d_->clipRep->HandlesOn();
  d_->clipRep->GetOutlineProperty()->SetOpacity(0.0); // the yellow outline is drawn above
  d_->clipRep->GetSelectedOutlineProperty()->SetOpacity(0.0);
  // Unlit and large: eye-dome lighting darkens what stands alone in depth.
  d_->clipRep->SetHandleSize(7.0);
  d_->clipRep->GetHandleProperty()->SetColor(1.0, 0.9, 0.2);
  d_->clipRep->GetHandleProperty()->LightingOff();
  d_->clipRep->GetSelectedHandleProperty()->SetColor(1.0, 1.0, 1.0);
  d_->clipRep->GetSelectedHandleProperty()->LightingOff();
  d_->clipRep->GetFaceProperty()->SetOpacity(0.0);
  d_->clipHandles->SetInteractor(d_->window->GetInteractor());
  // In the cloud's renderer: picking the middle handle fails in the overlay layer.
  d_->clipHandles->SetDefaultRenderer(d_->renderer);
  d_->clipHandles->SetRepresentation(d_->clipRep);
  d_->clipHandles->RotationEnabledOff();
  d_->clipHandles->ScalingEnabledOff();
  d_->clipHandles->AddObserver(vtkCommand::StartInteractionEvent, this, &CloudView::startClipDrag);
  d_->clipHandles->AddObserver(vtkCommand::InteractionEvent, this, &CloudView::clipDragged);
  d_->clipHandles->AddObserver(vtkCommand::EndInteractionEvent, this, &CloudView::endClipDrag);

  // A press on the gizmo is VTK's; its release tells a click (snap) from a drag (turn).
  d_->vtkWidget->installEventFilter(this);

  d_->legend = new ViewLegend(d_->vtkWidget);
  d_->legend->move(10, 10);

  d_->restTimer.setSingleShot(true);
  d_->restTimer.setInterval(250);
  connect(&d_->restTimer, &QTimer::timeout, this, &CloudView::drawFullCloud);
  setMinimumSize(160, 120);
}

CloudView::~CloudView()
{
  // Release GL resources while the context still exists (the VTK widget is a child, destroyed
  // after this body).
  d_->restTimer.stop();
  d_->marker->SetEnabled(0);
  d_->window->MakeCurrent();
  d_->edl->ReleaseGraphicsResources(d_->window);
  d_->mapper->ReleaseGraphicsResources(d_->window);
  d_->renderer->RemoveAllViewProps();
}

void CloudView::setCloud(std::shared_ptr<PointCloud> cloud)
{
  if (!cloud || cloud->empty())
  {
    clearCloud();
    return;
  }
  d_->restTimer.stop();
  d_->cloud = std::move(cloud);
  const PointCloud& c = *d_->cloud;
  const Bounds world = c.bounds();
  double local[6];
  for (int a = 0; a < 3; ++a)
  {
    local[2 * a] = world.min[a] - c.origin()[a];
    local[2 * a + 1] = world.max[a] - c.origin()[a];
  }
  std::copy(local, local + 6, d_->bounds);
  d_->clip = ClipRegion();
  d_->mapper->SetClip(d_->clip);
  const bool hadCell = d_->cell.has_value();
  d_->cell.reset();
  d_->mapper->SetCellFilter(-1, -1);
  d_->updateOutline();
  d_->partition = nullptr;
  d_->index = nullptr;
  d_->colorizer = std::make_unique<PointColorizer>(c, d_->schema);
  d_->colorizer->setHiddenClasses(d_->hidden);
  d_->mode = d_->colorizer->defaultMode();
  d_->colorizer->setMode(d_->mode);
  d_->mapper->SetPoints(c.xyz(), c.size(), local);
  d_->mapper->SetPrediction(c.hasPrediction() ? c.prediction() : nullptr);
  d_->copyAllLabels();
  d_->uploadPalette();
  d_->applyMode();
  d_->mapper->SetSubset(sampleForBudget(c.size(), d_->budget));
  d_->mapper->SetDrawSubset(false);
  setStandardView(StandardView::Iso);
  d_->refreshLegend();
  Q_EMIT colorModeChanged(d_->mode);
  Q_EMIT clipRegionChanged();
  if (hadCell)
    Q_EMIT cellFilterChanged();
}

void CloudView::clearCloud()
{
  d_->restTimer.stop();
  d_->mapper->ClearPoints();
  d_->colorizer.reset();
  d_->cloud.reset();
  d_->partition = nullptr;
  d_->index = nullptr;
  d_->clip = ClipRegion();
  d_->mapper->SetClip(d_->clip);
  d_->cell.reset();
  d_->mapper->SetCellFilter(-1, -1);
  d_->updateOutline();
  d_->legend->clear();
  d_->window->Render();
}

const std::shared_ptr<PointCloud>& CloudView::cloud() const
{
  return d_->cloud;
}

bool CloudView::hasCloud() const
{
  return d_->cloud != nullptr;
}

void CloudView::setSchema(const ClassSchema& schema)
{
  d_->schema = schema;
  if (d_->cloud)
  {
    d_->colorizer = std::make_unique<PointColorizer>(*d_->cloud, d_->schema);
    d_->colorizer->setHiddenClasses(d_->hidden);
    d_->colorizer->setPartition(d_->partition, d_->index);
    d_->colorizer->setSuperpointLevel(d_->superpointLevel);
    d_->colorizer->setMode(d_->mode);
    d_->refreshLegend();
    updateAllColors();
  }
}

bool CloudView::isColorModeAvailable(ColorMode mode) const
{
  return d_->colorizer && d_->colorizer->isAvailable(mode);
}

ColorMode CloudView::colorMode() const
{
  return d_->mode;
}

void CloudView::setColorMode(ColorMode mode)
{
  if (!isColorModeAvailable(mode) || mode == d_->mode)
    return;
  d_->mode = mode;
  d_->colorizer->setMode(mode);
  d_->applyMode();
  d_->refreshLegend();
  d_->window->Render();
  Q_EMIT colorModeChanged(mode);
}

void CloudView::updateColors(const std::uint32_t* indices, std::size_t count)
{
  if (!d_->colorizer)
    return;
  const std::size_t n = d_->cloud->size();
  std::uint8_t* shown = d_->mapper->GetLabels();
  const std::uint8_t* labels = d_->cloud->hasLabels() ? d_->cloud->labels() : nullptr;
  for (std::size_t k = 0; k < count; ++k)
    if (indices[k] < n)
      shown[indices[k]] = labels ? labels[indices[k]] : kUnlabelled;
  d_->mapper->MarkLabelsModified(indices, count);
  d_->window->Render();
}

void CloudView::updateAllColors()
{
  if (!d_->colorizer)
    return;
  // The cloud may have gained a class or prediction column since it was set.
  d_->mapper->SetPrediction(d_->cloud->hasPrediction() ? d_->cloud->prediction() : nullptr);
  d_->copyAllLabels();
  d_->uploadPalette();
  d_->applyMode();
  d_->window->Render();
}

void CloudView::previewLabels(const std::uint32_t* indices, std::size_t count,
  std::uint8_t classId)
{
  if (!d_->colorizer)
    return;
  const std::size_t n = d_->cloud->size();
  std::uint8_t* shown = d_->mapper->GetLabels();
  for (std::size_t k = 0; k < count; ++k)
    if (indices[k] < n)
      shown[indices[k]] = classId;
  d_->mapper->MarkLabelsModified(indices, count);
  d_->window->Render();
}

std::uint8_t CloudView::displayedLabel(std::uint32_t point) const
{
  if (!d_->cloud || point >= d_->cloud->size())
    return kUnlabelled;
  return d_->mapper->GetLabels()[point];
}

std::array<std::uint8_t, 3> CloudView::classColor(std::uint8_t classId) const
{
  if (d_->colorizer)
    return d_->colorizer->classColor(classId);
  const ClassInfo* info = d_->schema.find(classId);
  return info ? info->color : std::array<std::uint8_t, 3>{ 150, 150, 150 };
}

const ClassSchema& CloudView::schema() const
{
  return d_->schema;
}

void CloudView::setPartition(const Partition* partition, const SuperpointIndex* index)
{
  d_->partition = partition;
  d_->index = index;
  if (d_->index)
    d_->superpointLevel = std::clamp(d_->superpointLevel, 1, std::max(1, index->levelCount()));
  if (!d_->colorizer)
    return;
  d_->colorizer->setPartition(partition, index);
  d_->colorizer->setSuperpointLevel(d_->superpointLevel);
  if (!isColorModeAvailable(d_->mode))
  {
    d_->mode = d_->colorizer->defaultMode();
    d_->colorizer->setMode(d_->mode);
    Q_EMIT colorModeChanged(d_->mode);
  }
  d_->refreshLegend();
  d_->applyMode();
  d_->window->Render();
}

void CloudView::setSuperpointLevel(int level)
{
  const int levels = d_->index ? d_->index->levelCount() : 1;
  level = std::clamp(level, 1, std::max(1, levels));
  if (level == d_->superpointLevel)
    return;
  d_->superpointLevel = level;
  if (!d_->colorizer)
    return;
  d_->colorizer->setSuperpointLevel(level);
  if (d_->mode == ColorMode::Superpoints)
  {
    d_->applyMode();
    d_->window->Render();
  }
}

int CloudView::superpointLevel() const
{
  return d_->superpointLevel;
}

void CloudView::flyTo(const std::uint32_t* indices, std::size_t count, double context)
{
  if (!d_->cloud || count == 0)
    return;
  const float* xyz = d_->cloud->xyz();
  const std::size_t n = d_->cloud->size();
  double lo[3] = { std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
    std::numeric_limits<double>::max() };
  double hi[3] = { -lo[0], -lo[1], -lo[2] };
  std::size_t used = 0;
  for (std::size_t k = 0; k < count; ++k)
  {
    if (indices[k] >= n)
      continue;
    ++used;
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = std::min(lo[a], double(xyz[3 * std::size_t(indices[k]) + a]));
      hi[a] = std::max(hi[a], double(xyz[3 * std::size_t(indices[k]) + a]));
    }
  }
  if (used == 0)
    return;
  // A small target still gets some context around it.
  const double extent =
    std::max({ hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], context, 1e-3 });
  vtkCamera* camera = d_->renderer->GetActiveCamera();
  double direction[3];
  camera->GetDirectionOfProjection(direction);
  const double focal[3] = { (lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2 };
  const double angle = camera->GetViewAngle() * 3.14159265358979 / 180.0;
  const double distance = 1.5 * extent / (2 * std::tan(angle / 2));
  camera->SetFocalPoint(focal);
  camera->SetPosition(focal[0] - direction[0] * distance, focal[1] - direction[1] * distance,
    focal[2] - direction[2] * distance);
  if (camera->GetParallelProjection())
    camera->SetParallelScale(0.75 * extent);
  d_->renderer->ResetCameraClippingRange();
  drawFullCloud();
}

bool CloudView::flyToSuperpoint(int level, std::uint32_t superpoint, double context)
{
  if (!d_->index || level < 1 || level > d_->index->levelCount() ||
    superpoint >= d_->index->superpointCount(level))
    return false;
  const PointSpan span = d_->index->pointsOf(level, superpoint);
  flyTo(span.first, span.count, context);
  return true;
}

ViewProjection CloudView::viewProjection() const
{
  const int* size = d_->window->GetSize();
  const int width = std::max(1, size[0]), height = std::max(1, size[1]);
  vtkCamera* camera = d_->renderer->GetActiveCamera();
  vtkMatrix4x4* vm = camera->GetCompositeProjectionTransformMatrix(
    d_->renderer->GetTiledAspectRatio(), -1, 1);
  std::array<double, 16> m{};
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      m[static_cast<std::size_t>(c * 4 + r)] = vm->GetElement(r, c);
  return ViewProjection(m, width, height);
}

double CloudView::devicePixelRatio() const
{
  return d_->vtkWidget->devicePixelRatioF();
}

std::vector<float> CloudView::readDepth(int x, int y, int width, int height)
{
  const int* size = d_->window->GetSize();
  const int x0 = std::max(0, x), y0 = std::max(0, y);
  const int x1 = std::min(size[0], x + width), y1 = std::min(size[1], y + height);
  if (x1 <= x0 || y1 <= y0 || d_->mapper->GetFrameCount() == 0)
    return {};
  std::vector<float> depth(static_cast<std::size_t>(x1 - x0) * static_cast<std::size_t>(y1 - y0));
  d_->window->MakeCurrent();
  d_->window->GetZbufferData(x0, y0, x1 - 1, y1 - 1, depth.data());
  return depth;
}

void CloudView::redraw()
{
  drawFullCloud();
}

void CloudView::setHiddenClasses(const std::bitset<256>& hidden)
{
  const bool changed = d_->hidden != hidden;
  d_->hidden = hidden;
  if (d_->colorizer)
  {
    d_->colorizer->setHiddenClasses(hidden);
    d_->uploadPalette();
    d_->refreshLegend();
    d_->window->Render();
  }
  if (changed)
    Q_EMIT hiddenClassesChanged();
}

std::bitset<256> CloudView::hiddenClasses() const
{
  return d_->hidden;
}

void CloudView::setClipRegion(const ClipRegion& region)
{
  if (region == d_->clip)
    return;
  d_->clip = region;
  d_->mapper->SetClip(region);
  d_->updateOutline();
  d_->window->Render();
  Q_EMIT clipRegionChanged();
}

const ClipRegion& CloudView::clipRegion() const
{
  return d_->clip;
}

std::array<double, 6> CloudView::localBounds() const
{
  std::array<double, 6> b{};
  std::copy(d_->bounds, d_->bounds + 6, b.begin());
  return b;
}

void CloudView::setCellFilter(std::optional<Cell> cell)
{
  if (cell == d_->cell)
    return;
  d_->cell = cell;
  d_->mapper->SetCellFilter(cell ? cell->truth : -1, cell ? cell->predicted : -1);
  drawFullCloud();
  Q_EMIT cellFilterChanged();
}

std::optional<CloudView::Cell> CloudView::cellFilter() const
{
  return d_->cell;
}

bool CloudView::passesCellFilter(std::uint32_t point) const
{
  if (!d_->cell || !d_->cloud || point >= d_->cloud->size())
    return true;
  const PointCloud& c = *d_->cloud;
  const std::uint8_t label = c.hasLabels() ? c.labels()[point] : kUnlabelled;
  const bool predicted = !c.hasPrediction() || c.prediction()[point] == d_->cell->predicted;
  return label == d_->cell->truth && predicted;
}

void CloudView::setLegendVisible(bool on)
{
  d_->legend->setEnabled(on);
  d_->legend->setVisible(on && d_->cloud);
}

bool CloudView::isLegendVisible() const
{
  return d_->legend->isEnabled();
}

QWidget* CloudView::legendWidget() const
{
  return d_->legend;
}

void CloudView::setOrientationMarkerVisible(bool on)
{
  d_->marker->SetEnabled(on ? 1 : 0);
  d_->window->Render();
}

QPoint CloudView::orientationHandlePosition(int axis, bool positive) const
{
  vtkRenderer* gizmo = d_->marker->GetDefaultRenderer();
  if (!gizmo || axis < 0 || axis > 2 || !isOrientationMarkerVisible())
    return { -1, -1 };
  // The gizmo turns with the view's camera; each axis has a handle at either end.
  auto* rep = vtkCameraOrientationRepresentation::SafeDownCast(d_->marker->GetRepresentation());
  double unit[3] = { 0, 0, 0 };
  unit[axis] = positive ? 1.0 : -1.0;
  double direction[3];
  rep->GetTransform()->TransformVector(unit, direction);
  // The handle is the actor whose centre lies furthest along that direction (the shafts and
  // the container are centred on the origin).
  vtkNew<vtkPropCollection> props;
  rep->GetActors(props);
  double world[4] = { 0, 0, 0, 1 }, bestCosine = 0.95;
  props->InitTraversal();
  while (vtkProp* prop = props->GetNextProp())
  {
    const double* b = prop->GetBounds();
    if (!b)
      continue;
    const double c[3] = { (b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2 };
    const double norm = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    if (norm < 0.2)
      continue;
    const double cosine = (c[0] * direction[0] + c[1] * direction[1] + c[2] * direction[2]) / norm;
    if (cosine > bestCosine)
      bestCosine = cosine, world[0] = c[0], world[1] = c[1], world[2] = c[2];
  }
  if (bestCosine == 0.95)
    return { -1, -1 };
  gizmo->SetWorldPoint(world);
  gizmo->WorldToDisplay();
  double display[3];
  gizmo->GetDisplayPoint(display);
  const double ratio = d_->vtkWidget->devicePixelRatioF();
  return { static_cast<int>(std::lround(display[0] / ratio)),
    static_cast<int>(std::lround((d_->window->GetSize()[1] - 1 - display[1]) / ratio)) };
}

QRect CloudView::orientationMarkerRect() const
{
  vtkRenderer* gizmo = d_->marker->GetDefaultRenderer();
  if (!gizmo || !isOrientationMarkerVisible())
    return {};
  const double* v = gizmo->GetViewport();
  const int* size = d_->window->GetSize();
  const double ratio = d_->vtkWidget->devicePixelRatioF();
  const double left = v[0] * size[0] / ratio, right = v[2] * size[0] / ratio;
  const double top = (1.0 - v[3]) * size[1] / ratio, bottom = (1.0 - v[1]) * size[1] / ratio;
  return QRect(QPoint(static_cast<int>(left), static_cast<int>(top)),
    QPoint(static_cast<int>(right) - 1, static_cast<int>(bottom) - 1));
}

bool CloudView::takesPress(const QPoint& at) const
{
  if (orientationMarkerRect().contains(at))
    return true;
  if (!d_->clipHandles->GetEnabled())
    return false;
  const double ratio = d_->vtkWidget->devicePixelRatioF();
  const int x = static_cast<int>(std::lround(at.x() * ratio));
  const int y = d_->window->GetSize()[1] - 1 - static_cast<int>(std::lround(at.y() * ratio));
  const int state = d_->clipRep->ComputeInteractionState(x, y, 0);
  return state >= vtkBoxRepresentation::MoveF0 && state <= vtkBoxRepresentation::Translating;
}

QPoint CloudView::clipHandlePosition(int handle) const
{
  if (!d_->clipHandles->GetEnabled() || handle < 0 || handle > 6)
    return { -1, -1 };
  // The hexahedron's points 8-13 are its face centres (-x, +x, -y, +y, -z, +z), 14 its centre.
  vtkNew<vtkPolyData> hex;
  d_->clipRep->GetPolyData(hex);
  double world[4] = { 0, 0, 0, 1 };
  hex->GetPoints()->GetPoint(8 + handle, world);
  d_->renderer->SetWorldPoint(world);
  d_->renderer->WorldToDisplay();
  double display[3];
  d_->renderer->GetDisplayPoint(display);
  const double ratio = d_->vtkWidget->devicePixelRatioF();
  return { static_cast<int>(std::lround(display[0] / ratio)),
    static_cast<int>(std::lround((d_->window->GetSize()[1] - 1 - display[1]) / ratio)) };
}

void CloudView::startClipDrag()
{
  d_->clipDragging = true;
  startInteraction();
}

void CloudView::clipDragged()
{
  const ClipRegion region = d_->clipFromHandles();
  if (region == d_->clip)
    return;
  d_->clip = region;
  d_->mapper->SetClip(region);
  d_->updateOutline();
  Q_EMIT clipRegionChanged();
}

void CloudView::endClipDrag()
{
  d_->clipDragging = false;
  clipDragged();
  d_->updateOutline(); // a slab's handles back across the whole cloud
  endInteraction();
}

bool CloudView::eventFilter(QObject* watched, QEvent* event)
{
  if (watched != d_->vtkWidget)
    return false;
  if (event->type() == QEvent::MouseButtonPress)
  {
    auto* mouse = static_cast<QMouseEvent*>(event);
    d_->markerPress.reset();
    if (mouse->button() == Qt::LeftButton && orientationMarkerRect().contains(mouse->pos()))
    {
      d_->markerPress = mouse->pos();
      startInteraction();
    }
  }
  else if (event->type() == QEvent::MouseButtonRelease && d_->markerPress)
  {
    const bool click =
      (static_cast<QMouseEvent*>(event)->pos() - *d_->markerPress).manhattanLength() <= 3;
    d_->markerPress.reset();
    // After VTK has seen the release (it turns the camera to the clicked axis then).
    QMetaObject::invokeMethod(this, click ? &CloudView::frameAfterSnap : &CloudView::endInteraction,
      Qt::QueuedConnection);
  }
  return false;
}

void CloudView::frameAfterSnap()
{
  // The gizmo has turned the camera to look along the clicked axis: frame the whole cloud from
  // there, as the standard views do.
  resetView();
}

bool CloudView::isOrientationMarkerVisible() const
{
  return d_->marker->GetEnabled() != 0;
}

void CloudView::setPointBudget(std::size_t budget)
{
  d_->budget = std::max<std::size_t>(budget, 1000);
  if (d_->cloud)
    d_->mapper->SetSubset(sampleForBudget(d_->cloud->size(), d_->budget));
}

std::size_t CloudView::pointBudget() const
{
  return d_->budget;
}

void CloudView::setPointSize(double pixels)
{
  d_->mapper->SetPointSize(static_cast<float>(std::clamp(pixels, 1.0, 10.0)));
  d_->window->Render();
}

double CloudView::pointSize() const
{
  return d_->mapper->GetPointSize();
}

void CloudView::setEyeDomeLighting(bool on)
{
  d_->eyeDome = on;
  if (on)
    d_->renderer->SetPass(d_->edl);
  else
  {
    d_->window->MakeCurrent();
    d_->edl->ReleaseGraphicsResources(d_->window);
    d_->renderer->SetPass(nullptr);
  }
  d_->window->Render();
}

bool CloudView::eyeDomeLighting() const
{
  return d_->eyeDome;
}

void CloudView::setRestDelay(std::chrono::milliseconds delay)
{
  d_->restTimer.setInterval(static_cast<int>(delay.count()));
}

void CloudView::setStandardView(StandardView view)
{
  vtkCamera* camera = d_->renderer->GetActiveCamera();
  double direction[3] = { 1, -1, 1 }; // from the focal point towards the camera
  double up[3] = { 0, 0, 1 };
  switch (view)
  {
    case StandardView::Top:
      direction[0] = 0, direction[1] = 0, direction[2] = 1;
      up[0] = 0, up[1] = 1, up[2] = 0;
      break;
    case StandardView::Front:
      direction[0] = 0, direction[1] = -1, direction[2] = 0;
      break;
    case StandardView::Side:
      direction[0] = 1, direction[1] = 0, direction[2] = 0;
      break;
    case StandardView::Iso:
      break;
  }
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(direction);
  camera->SetViewUp(up);
  resetView();
}

void CloudView::resetView()
{
  d_->renderer->ResetCamera();
  // ResetCamera fits the bounding sphere, which leaves a long bridge small in the frame.
  d_->renderer->GetActiveCamera()->Zoom(1.3);
  d_->renderer->ResetCameraClippingRange();
  drawFullCloud();
}

QImage CloudView::renderImage()
{
  drawFullCloud();
  return d_->vtkWidget->grabFramebuffer().convertToFormat(QImage::Format_RGB32);
}

void CloudView::renderFrame(bool budget)
{
  d_->mapper->SetDrawSubset(budget);
  d_->renderer->SetPass(d_->eyeDome && !budget ? d_->edl.GetPointer() : nullptr);
  d_->window->Render();
  d_->window->WaitForCompletion();
}

void CloudView::finishDrawing()
{
  d_->window->WaitForCompletion();
}

QString CloudView::graphicsDescription() const
{
  // VTK's capability report holds "OpenGL renderer string: ..." and "OpenGL version string: ...".
  const char* report = d_->window->ReportCapabilities();
  QStringList parts;
  for (const QString& line : QString::fromUtf8(report ? report : "").split('\n'))
    if (line.startsWith("OpenGL renderer string:") || line.startsWith("OpenGL version string:"))
      parts << line.section(':', 1).trimmed();
  return parts.isEmpty() ? QStringLiteral("unknown") : parts.join(QStringLiteral(", OpenGL "));
}

bool CloudView::isDrawingBudget() const
{
  return d_->mapper->GetDrawSubset();
}

std::size_t CloudView::lastDrawnPointCount() const
{
  return d_->mapper->GetLastDrawnCount();
}

std::chrono::steady_clock::time_point CloudView::lastDrawIssued() const
{
  return d_->mapper->GetLastDrawIssued();
}

std::uint64_t CloudView::frameCount() const
{
  return d_->mapper->GetFrameCount();
}

std::size_t CloudView::lastColorUploadBytes() const
{
  return d_->mapper->GetLastUploadBytes();
}

QWidget* CloudView::renderWidget() const
{
  return d_->vtkWidget;
}

std::array<double, 3> CloudView::viewDirection() const
{
  double p[3];
  d_->renderer->GetActiveCamera()->GetDirectionOfProjection(p);
  return { p[0], p[1], p[2] };
}

void CloudView::startInteraction()
{
  d_->restTimer.stop();
  if (d_->mapper->GetSubsetSize() < d_->mapper->GetPointCount())
    d_->mapper->SetDrawSubset(true);
  // Eye-dome lighting is a handful of full-window passes: nothing on a GPU, but on software GL
  // it costs more than the budget's points, so moving frames go without it.
  if (d_->eyeDome)
    d_->renderer->SetPass(nullptr);
  Q_EMIT interactionStarted();
}

void CloudView::endInteraction()
{
  d_->restTimer.start();
}

void CloudView::drawFullCloud()
{
  d_->restTimer.stop();
  d_->mapper->SetDrawSubset(false);
  if (d_->eyeDome)
    d_->renderer->SetPass(d_->edl);
  d_->window->Render();
  Q_EMIT fullCloudDrawn();
}

} // namespace trestle::widgets
