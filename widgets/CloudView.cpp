#include "widgets/CloudView.h"

#include "core/cloud/ClassSchema.h"
#include "core/cloud/PointCloud.h"
#include "widgets/BudgetSample.h"
#include "widgets/PointCloudMapper.h"
#include "widgets/PointColorizer.h"

#include <QStringList>
#include <QSurfaceFormat>
#include <QTimer>
#include <QVBoxLayout>
#include <QVTKOpenGLNativeWidget.h>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkEDLShading.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLRenderer.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderWindowInteractor.h>

#include <cmath>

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

  std::shared_ptr<PointCloud> cloud;
  ClassSchema schema = ClassSchema::bridge4();
  std::unique_ptr<PointColorizer> colorizer;
  ColorMode mode = ColorMode::Elevation;
  std::bitset<256> hidden;
  std::size_t budget = kDefaultPointBudget;
  bool eyeDome = true;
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
  d_->edl->SetDelegatePass(d_->basicPasses);
  d_->renderer->SetPass(d_->edl);

  d_->window->GetInteractor()->SetInteractorStyle(d_->style);
  d_->style->AddObserver(vtkCommand::StartInteractionEvent, this, &CloudView::startInteraction);
  d_->style->AddObserver(vtkCommand::EndInteractionEvent, this, &CloudView::endInteraction);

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
  d_->colorizer = std::make_unique<PointColorizer>(c, d_->schema);
  d_->colorizer->setHiddenClasses(d_->hidden);
  d_->mode = d_->colorizer->defaultMode();
  d_->colorizer->setMode(d_->mode);
  d_->mapper->SetPoints(c.xyz(), c.size(), local);
  d_->colorizer->colorizeAll(d_->mapper->GetColors());
  d_->mapper->SetSubset(sampleForBudget(c.size(), d_->budget));
  d_->mapper->SetDrawSubset(false);
  setStandardView(StandardView::Iso);
  Q_EMIT colorModeChanged(d_->mode);
}

void CloudView::clearCloud()
{
  d_->restTimer.stop();
  d_->mapper->ClearPoints();
  d_->colorizer.reset();
  d_->cloud.reset();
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
    d_->colorizer->setMode(d_->mode);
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
  updateAllColors();
  Q_EMIT colorModeChanged(mode);
}

void CloudView::updateColors(const std::uint32_t* indices, std::size_t count)
{
  if (!d_->colorizer)
    return;
  d_->colorizer->colorizePoints(d_->mapper->GetColors(), indices, count);
  d_->mapper->MarkColorsModified(indices, count);
  d_->window->Render();
}

void CloudView::updateAllColors()
{
  if (!d_->colorizer)
    return;
  d_->colorizer->colorizeAll(d_->mapper->GetColors());
  d_->mapper->MarkAllColorsModified();
  d_->window->Render();
}

void CloudView::setHiddenClasses(const std::bitset<256>& hidden)
{
  d_->hidden = hidden;
  if (d_->colorizer)
  {
    d_->colorizer->setHiddenClasses(hidden);
    updateAllColors();
  }
}

std::bitset<256> CloudView::hiddenClasses() const
{
  return d_->hidden;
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
