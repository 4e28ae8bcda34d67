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
// Hidden points (alpha 0) are moved outside the clip volume so they cost no fragments.
const char* const kVertexShader = R"(//VTK::System::Dec
in vec3 vertexMC;
in vec4 pointColor;
uniform mat4 MCDCMatrix;
out vec4 vertexColor;
void main()
{
  vertexColor = pointColor;
  gl_Position = pointColor.a > 0.0 ? MCDCMatrix * vec4(vertexMC, 1.0) : vec4(2.0, 2.0, 2.0, 1.0);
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
  this->Subset.clear();
  this->DrawSubset = false;
  this->PositionsUploaded = false;
  this->ColorsAllocated = false;
  this->SubsetUploaded = false;
  this->AnyDirty = false;
  this->Modified();
}

void PointCloudMapper::ClearPoints()
{
  this->Xyz = nullptr;
  this->Count = 0;
  this->Colors.clear();
  this->DirtyBlocks.clear();
  this->Subset.clear();
  this->Subset.shrink_to_fit();
  vtkMath::UninitializeBounds(this->Bounds);
  this->PositionsUploaded = this->ColorsAllocated = this->SubsetUploaded = false;
  // Give the GPU copies back now rather than when the window closes.
  this->PositionBuffer->ReleaseGraphicsResources();
  this->ColorBuffer->ReleaseGraphicsResources();
  this->SubsetBuffer->ReleaseGraphicsResources();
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
  if (!this->SubsetUploaded && !this->Subset.empty())
  {
    this->SubsetBuffer->Upload(this->Subset.data(), this->Subset.size(),
      vtkOpenGLBufferObject::ElementArrayBuffer);
    this->SubsetUploaded = true;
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
  if (!positions || !colors)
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
  this->VertexArray->ReleaseGraphicsResources();
  this->BoundProgram = nullptr;
  this->PositionsUploaded = this->ColorsAllocated = this->SubsetUploaded = false;
  vtkMapper::ReleaseGraphicsResources(window);
}

} // namespace trestle::widgets
