#include "widgets/PointCloudMapper.h"

#include <vtkActor.h>
#include <vtkInformation.h>
#include <vtkMath.h>
#include <vtkMatrix3x3.h>
#include <vtkMatrix4x4.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLBufferObject.h>
#include <vtkOpenGLCamera.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLShaderCache.h>
#include <vtkOpenGLState.h>
#include <vtkOpenGLVertexArrayObject.h>
#include <vtkRenderer.h>
#include <vtkShaderProgram.h>
#include <vtk_glew.h>

#include <algorithm>
#include <cstring>

namespace trestle::widgets
{
namespace
{
// Hidden points (their class's palette alpha is 0, or outside the clip region unless it dims
// them) are moved outside the clip volume so they cost
// no fragments. Class ids arrive as unnormalised bytes (floats 0..255 in the shader).
const char* const kVertexShader = R"(//VTK::System::Dec
in vec3 vertexMC;
in vec4 pointColor;
in float pointLabel;
in float pointPrediction;
uniform mat4 MCDCMatrix;
uniform vec4 palette[256];
uniform int colorSource;
uniform int clipShape;
uniform vec3 clipMin;
uniform vec3 clipMax;
uniform vec3 clipNormal;
uniform vec2 clipRange;
uniform int clipInvert;
uniform int clipDim;
uniform int filterTruth;
uniform int filterPrediction;
out vec4 vertexColor;
void main()
{
  bool inside = true;
  if (clipShape == 1)
    inside = all(greaterThanEqual(vertexMC, clipMin)) && all(lessThanEqual(vertexMC, clipMax));
  else if (clipShape == 2)
  {
    float d = dot(clipNormal, vertexMC);
    inside = d >= clipRange.x && d <= clipRange.y;
  }
  if (clipShape != 0 && clipInvert == 1)
    inside = !inside;
  vec4 labelColor = palette[int(pointLabel + 0.5)];
  vec3 color = pointColor.rgb;
  if (colorSource == 1)
    color = labelColor.rgb;
  else if (colorSource == 2)
    color = palette[int(pointPrediction + 0.5)].rgb;
  else if (colorSource == 3)
    color = (pointLabel < 254.5 && abs(pointLabel - pointPrediction) > 0.5)
      ? vec3(0.93, 0.16, 0.12) : vec3(0.45, 0.47, 0.5);
  if (!inside)
    color = mix(color, vec3(0.5), 0.6) * 0.5;
  vertexColor = vec4(color, 1.0);
  bool cell = (filterTruth < 0 || abs(pointLabel - float(filterTruth)) < 0.5) &&
    (filterPrediction < 0 || abs(pointPrediction - float(filterPrediction)) < 0.5);
  bool drawn = labelColor.a > 0.5 && (inside || clipDim == 1) && cell;
  gl_Position = drawn ? MCDCMatrix * vec4(vertexMC, 1.0) : vec4(2.0, 2.0, 2.0, 1.0);
}
)";

const char* const kFragmentShader = R"(//VTK::System::Dec
//VTK::Output::Dec
in vec4 vertexColor;
void main()
{
  gl_FragData[0] = vec4(vertexColor.rgb, 1.0);
}
)";
} // namespace

vtkStandardNewMacro(PointCloudMapper);

PointCloudMapper::PointCloudMapper()
{
  this->ScalarVisibilityOff();
  vtkMath::UninitializeBounds(this->Bounds);
}

PointCloudMapper::~PointCloudMapper() = default;

int PointCloudMapper::FillInputPortInformation(int port, vtkInformation* info)
{
  // The points come from SetPoints; the pipeline input VTK's helpers look for stays empty.
  int ok = vtkMapper::FillInputPortInformation(port, info);
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return ok;
}

void PointCloudMapper::SetPoints(const float* xyz, std::size_t count, const double bounds[6])
{
  this->Xyz = xyz;
  this->Count = count;
  std::copy(bounds, bounds + 6, this->Bounds);
  this->Colors = trestle::Array<std::uint8_t>(4 * count, 255);
  this->DirtyBlocks.assign((count + kBlockPoints - 1) / kBlockPoints, 0);
  this->Labels = trestle::Array<std::uint8_t>(count, 255);
  this->DirtyLabelBlocks.assign((count + kLabelBlockPoints - 1) / kLabelBlockPoints, 0);
  this->AnyLabelDirty = false;
  this->LabelsAllocated = false;
  this->Prediction.clear();
  this->PredictionUploaded = false;
  this->Subset.clear();
  this->DrawSubset = false;
  this->PositionsUploaded = false;
  this->ColorsAllocated = false;
  this->SubsetUploaded = false;
  this->AnyDirty = false;
  this->Modified();
}

void PointCloudMapper::SetClip(const trestle::ClipRegion& region)
{
  ClipUniforms c;
  c.shape = region.shape == trestle::ClipRegion::Shape::Box    ? 1
            : region.shape == trestle::ClipRegion::Shape::Slab ? 2
                                                               : 0;
  for (int a = 0; a < 3; ++a)
  {
    c.min[a] = static_cast<float>(region.boxMin[a]);
    c.max[a] = static_cast<float>(region.boxMax[a]);
    c.normal[a] = static_cast<float>(region.normal[a]);
  }
  c.range[0] = static_cast<float>(region.slabMin);
  c.range[1] = static_cast<float>(region.slabMax);
  c.invert = region.invert;
  c.dim = region.dimOutside;
  this->Clip = c;
  this->Modified();
}

void PointCloudMapper::ClearPoints()
{
  this->Xyz = nullptr;
  this->Count = 0;
  this->Colors.clear();
  this->DirtyBlocks.clear();
  this->Labels.clear();
  this->DirtyLabelBlocks.clear();
  this->Prediction.clear();
  this->LabelsAllocated = this->PredictionUploaded = false;
  this->Subset.clear();
  this->Subset.shrink_to_fit();
  vtkMath::UninitializeBounds(this->Bounds);
  this->PositionsUploaded = this->ColorsAllocated = this->SubsetUploaded = false;
  // Give the GPU copies back now rather than when the window closes.
  this->PositionBuffer->ReleaseGraphicsResources();
  this->ColorBuffer->ReleaseGraphicsResources();
  this->SubsetBuffer->ReleaseGraphicsResources();
  this->LabelBuffer->ReleaseGraphicsResources();
  this->PredictionBuffer->ReleaseGraphicsResources();
  this->BoundProgram = nullptr;
  this->Modified();
}

void PointCloudMapper::MarkColorsModified(std::size_t first, std::size_t last)
{
  last = std::min(last, this->Count);
  if (first >= last)
    return;
  for (std::size_t b = first / kBlockPoints; b <= (last - 1) / kBlockPoints; ++b)
    this->DirtyBlocks[b] = 1;
  this->AnyDirty = true;
  this->Modified();
}

void PointCloudMapper::MarkColorsModified(const std::uint32_t* indices, std::size_t count)
{
  for (std::size_t i = 0; i < count; ++i)
    if (indices[i] < this->Count)
      this->DirtyBlocks[indices[i] / kBlockPoints] = 1;
  this->AnyDirty = this->AnyDirty || count > 0;
  this->Modified();
}

void PointCloudMapper::MarkAllColorsModified()
{
  std::fill(this->DirtyBlocks.begin(), this->DirtyBlocks.end(), 1);
  this->AnyDirty = this->Count > 0;
  this->Modified();
}

void PointCloudMapper::SetColorSource(ColorSource source)
{
  if (this->Source == source)
    return;
  this->Source = source;
  this->Modified();
}

void PointCloudMapper::MarkLabelsModified(const std::uint32_t* indices, std::size_t count)
{
  for (std::size_t i = 0; i < count; ++i)
    if (indices[i] < this->Count)
      this->DirtyLabelBlocks[indices[i] / kLabelBlockPoints] = 1;
  this->AnyLabelDirty = this->AnyLabelDirty || count > 0;
  this->Modified();
}

void PointCloudMapper::MarkAllLabelsModified()
{
  std::fill(this->DirtyLabelBlocks.begin(), this->DirtyLabelBlocks.end(), 1);
  this->AnyLabelDirty = this->Count > 0;
  this->Modified();
}

void PointCloudMapper::SetPrediction(const std::uint8_t* prediction)
{
  if (prediction && this->Count > 0)
  {
    this->Prediction = trestle::Array<std::uint8_t>(this->Count);
    std::memcpy(this->Prediction.data(), prediction, this->Count);
  }
  else
  {
    this->Prediction.clear();
    this->PredictionBuffer->ReleaseGraphicsResources();
  }
  this->PredictionUploaded = false;
  this->BoundProgram = nullptr;
  this->Modified();
}

void PointCloudMapper::SetPalette(const std::uint8_t* rgbaPerClass)
{
  for (int id = 0; id < 256; ++id)
    for (int c = 0; c < 4; ++c)
      this->Palette[id][c] = rgbaPerClass[4 * id + c] / 255.0f;
  this->Modified();
}

void PointCloudMapper::SetSubset(std::vector<std::uint32_t> indices)
{
  this->Subset = std::move(indices);
  this->SubsetUploaded = false;
  this->Modified();
}

void PointCloudMapper::SetDrawSubset(bool subset)
{
  if (this->DrawSubset == subset)
    return;
  this->DrawSubset = subset;
  this->Modified();
}

void PointCloudMapper::SetPointSize(float size)
{
  this->PointSize = std::max(1.0f, size);
  this->Modified();
}

double* PointCloudMapper::GetBounds()
{
  return this->Bounds;
}

void PointCloudMapper::UploadBuffers()
{
  this->LastUploadBytes = 0;
  if (!this->PositionsUploaded)
  {
    this->PositionBuffer->Upload(this->Xyz, 3 * this->Count, vtkOpenGLBufferObject::ArrayBuffer);
    this->PositionsUploaded = true;
    this->BoundProgram = nullptr; // the buffer may be new: attach it to the vertex array again
  }
  if (!this->ColorsAllocated)
  {
    this->ColorBuffer->Upload(this->Colors.data(), this->Colors.size(),
      vtkOpenGLBufferObject::ArrayBuffer);
    this->ColorsAllocated = true;
    this->BoundProgram = nullptr;
    this->LastUploadBytes = this->Colors.size();
    std::fill(this->DirtyBlocks.begin(), this->DirtyBlocks.end(), 0);
    this->AnyDirty = false;
  }
  else if (this->AnyDirty)
  {
    // One glBufferSubData per run of dirty blocks.
    this->ColorBuffer->Bind();
    const std::size_t blocks = this->DirtyBlocks.size();
    for (std::size_t b = 0; b < blocks;)
    {
      if (!this->DirtyBlocks[b])
      {
        ++b;
        continue;
      }
      std::size_t end = b;
      while (end < blocks && this->DirtyBlocks[end])
        this->DirtyBlocks[end++] = 0;
      const std::size_t first = b * kBlockPoints;
      const std::size_t last = std::min(this->Count, end * kBlockPoints);
      glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(4 * first),
        static_cast<GLsizeiptr>(4 * (last - first)), this->Colors.data() + 4 * first);
      this->LastUploadBytes += 4 * (last - first);
      b = end;
    }
    this->ColorBuffer->Release();
    this->AnyDirty = false;
  }
  this->UploadLabels();
  if (!this->SubsetUploaded && !this->Subset.empty())
  {
    this->SubsetBuffer->Upload(this->Subset.data(), this->Subset.size(),
      vtkOpenGLBufferObject::ElementArrayBuffer);
    this->SubsetUploaded = true;
  }
}

void PointCloudMapper::UploadLabels()
{
  if (!this->LabelsAllocated)
  {
    this->LabelBuffer->Upload(this->Labels.data(), this->Labels.size(),
      vtkOpenGLBufferObject::ArrayBuffer);
    this->LabelsAllocated = true;
    this->BoundProgram = nullptr;
    this->LastUploadBytes += this->Labels.size();
    std::fill(this->DirtyLabelBlocks.begin(), this->DirtyLabelBlocks.end(), 0);
    this->AnyLabelDirty = false;
  }
  else if (this->AnyLabelDirty)
  {
    this->LabelBuffer->Bind();
    const std::size_t blocks = this->DirtyLabelBlocks.size();
    for (std::size_t b = 0; b < blocks;)
    {
      if (!this->DirtyLabelBlocks[b])
      {
        ++b;
        continue;
      }
      std::size_t end = b;
      while (end < blocks && this->DirtyLabelBlocks[end])
        this->DirtyLabelBlocks[end++] = 0;
      const std::size_t first = b * kLabelBlockPoints;
      const std::size_t last = std::min(this->Count, end * kLabelBlockPoints);
      glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(first),
        static_cast<GLsizeiptr>(last - first), this->Labels.data() + first);
      this->LastUploadBytes += last - first;
      b = end;
    }
    this->LabelBuffer->Release();
    this->AnyLabelDirty = false;
  }
  if (!this->PredictionUploaded && !this->Prediction.empty())
  {
    this->PredictionBuffer->Upload(this->Prediction.data(), this->Prediction.size(),
      vtkOpenGLBufferObject::ArrayBuffer);
    this->PredictionUploaded = true;
    this->BoundProgram = nullptr;
    this->LastUploadBytes += this->Prediction.size();
  }
}

void PointCloudMapper::BindAttributes(vtkShaderProgram* program)
{
  // ShaderProgramChanged unbinds the vertex array, so it comes before Bind.
  const bool rebuild = program != this->BoundProgram;
  if (rebuild)
    this->VertexArray->ShaderProgramChanged();
  this->VertexArray->Bind();
  if (!rebuild)
    return;
  const bool positions = this->VertexArray->AddAttributeArray(program, this->PositionBuffer,
    "vertexMC", 0, 3 * sizeof(float), VTK_FLOAT, 3, false);
  const bool colors = this->VertexArray->AddAttributeArray(program, this->ColorBuffer,
    "pointColor", 0, 4, VTK_UNSIGNED_CHAR, 4, true);
  const bool labels = this->VertexArray->AddAttributeArray(program, this->LabelBuffer,
    "pointLabel", 0, 1, VTK_UNSIGNED_CHAR, 1, false);
  if (!this->Prediction.empty())
    this->VertexArray->AddAttributeArray(program, this->PredictionBuffer, "pointPrediction", 0, 1,
      VTK_UNSIGNED_CHAR, 1, false);
  else
    this->VertexArray->RemoveAttributeArray("pointPrediction");
  if (!positions || !colors || !labels)
    vtkErrorMacro("cannot attach the point buffers to the shader");
  this->BoundProgram = program;
}

void PointCloudMapper::Render(vtkRenderer* renderer, vtkActor* actor)
{
  this->LastDrawnCount = 0;
  if (!this->Xyz || this->Count == 0)
    return;
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow());
  auto* camera = vtkOpenGLCamera::SafeDownCast(renderer->GetActiveCamera());
  if (!window || !camera)
    return;

  vtkShaderProgram* program =
    window->GetShaderCache()->ReadyShaderProgram(kVertexShader, kFragmentShader, "");
  if (!program)
  {
    vtkErrorMacro("the point shader did not compile");
    return;
  }
  this->UploadBuffers();
  this->BindAttributes(program);

  vtkMatrix4x4* worldToView = nullptr;
  vtkMatrix3x3* normals = nullptr;
  vtkMatrix4x4* viewToDevice = nullptr;
  vtkMatrix4x4* worldToDevice = nullptr;
  camera->GetKeyMatrices(renderer, worldToView, normals, viewToDevice, worldToDevice);
  program->SetUniformMatrix("MCDCMatrix", worldToDevice);
  program->SetUniform4fv("palette", 256, this->Palette);
  ColorSource source = this->Source;
  if ((source == ColorSource::Prediction || source == ColorSource::Error) &&
    this->Prediction.empty())
    source = ColorSource::Label;
  program->SetUniformi("colorSource", static_cast<int>(source));
  program->SetUniformi("clipShape", this->Clip.shape);
  program->SetUniform3f("clipMin", this->Clip.min);
  program->SetUniform3f("clipMax", this->Clip.max);
  program->SetUniform3f("clipNormal", this->Clip.normal);
  program->SetUniform2f("clipRange", this->Clip.range);
  program->SetUniformi("clipInvert", this->Clip.invert ? 1 : 0);
  program->SetUniformi("clipDim", this->Clip.dim ? 1 : 0);
  const bool filterPrediction = this->FilterPrediction >= 0 && !this->Prediction.empty();
  program->SetUniformi("filterTruth", this->FilterTruth);
  program->SetUniformi("filterPrediction", filterPrediction ? this->FilterPrediction : -1);
  window->GetState()->vtkglPointSize(this->PointSize);

  const bool subset = this->DrawSubset && !this->Subset.empty() && this->SubsetUploaded;
  ++this->FrameCount;
  this->LastDrawIssued = std::chrono::steady_clock::now();
  if (subset)
  {
    this->SubsetBuffer->Bind();
    glDrawElements(GL_POINTS, static_cast<GLsizei>(this->Subset.size()), GL_UNSIGNED_INT, nullptr);
    this->SubsetBuffer->Release();
    this->LastDrawnCount = this->Subset.size();
  }
  else
  {
    glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(this->Count));
    this->LastDrawnCount = this->Count;
  }
  this->VertexArray->Release();
  (void)actor;
}

void PointCloudMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->PositionBuffer->ReleaseGraphicsResources();
  this->ColorBuffer->ReleaseGraphicsResources();
  this->SubsetBuffer->ReleaseGraphicsResources();
  this->LabelBuffer->ReleaseGraphicsResources();
  this->PredictionBuffer->ReleaseGraphicsResources();
  this->VertexArray->ReleaseGraphicsResources();
  this->BoundProgram = nullptr;
  this->PositionsUploaded = this->ColorsAllocated = this->SubsetUploaded = false;
  this->LabelsAllocated = this->PredictionUploaded = false;
  vtkMapper::ReleaseGraphicsResources(window);
}

} // namespace trestle::widgets
