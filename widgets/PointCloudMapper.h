#pragma once
// A VTK mapper that draws a point cloud straight from Trestle's interleaved float xyz buffer,
// with one RGBA colour per point (modes computed on the CPU: RGB, intensity, ramps), one class id
// per point (uint8) looked up in a 256-entry palette in the vertex shader (class, prediction and
// error modes, and hide/solo of classes in every mode), and a "budget" mode that draws only a
// precomputed subset of point indices while the camera moves.
//
// Why class ids on the GPU: a brush stroke changes the labels of scattered points; with colours
// only, every block holding one of them had to go up as RGBA (55 ms for a stroke at 20 M points).
// Now a stroke rewrites one byte per changed point and uploads small blocks of the label buffer.
//
// Why not vtkPolyDataMapper: it needs a vertex cell array (8-16 bytes per point on top of the
// positions) and rebuilds its index buffer and every vertex buffer whenever one array changes,
// which is far too slow for 20 M points edited at 60 strokes per second. This mapper holds the
// positions once on the GPU (the CPU copy stays the cloud's own), the colours once on the CPU and
// once on the GPU, and the budget as a small index buffer over the same vertex buffers.
//
// GUI thread only (it is a VTK object). The caller keeps the xyz buffer alive while it is set.

#include <vtkMapper.h>
#include <vtkNew.h>

#include "core/labels/ClipRegion.h"
#include "core/util/Array.h"

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <vector>

class vtkOpenGLBufferObject;
class vtkOpenGLVertexArrayObject;
class vtkShaderProgram;

namespace trestle::widgets
{

class PointCloudMapper : public vtkMapper
{
public:
  static PointCloudMapper* New();
  vtkTypeMacro(PointCloudMapper, vtkMapper)

  /// Sets the points to draw (count interleaved xyz triples, not owned) and their bounds in the
  /// same local coordinates. Allocates the colour buffer (opaque white) and clears the subset.
  void SetPoints(const float* xyz, std::size_t count, const double bounds[6]);
  void ClearPoints();
  std::size_t GetPointCount() const { return this->Count; }

  /// RGBA8 per point (4 * GetPointCount() bytes). Alpha 0 hides a point; any other alpha draws it
  /// opaque. After writing, call MarkColorsModified for what changed.
  std::uint8_t* GetColors() { return this->Colors.data(); }
  /// Marks colours of points [first, last) for upload before the next frame.
  void MarkColorsModified(std::size_t first, std::size_t last);
  /// Marks the colours of the given points (any order) for upload before the next frame.
  void MarkColorsModified(const std::uint32_t* indices, std::size_t count);
  void MarkAllColorsModified();

  /// What colours the points (the shader's choice per frame).
  enum class ColorSource
  {
    Rgba,       ///< the RGBA buffer
    Label,      ///< palette[label]
    Prediction, ///< palette[prediction]
    Error       ///< error colour where a labelled point's prediction differs, dim grey elsewhere
  };
  void SetColorSource(ColorSource source);
  ColorSource GetColorSource() const { return this->Source; }

  /// Class id per point (GetPointCount() bytes, 255 after SetPoints): drives the label palette
  /// modes and hiding. After writing, call MarkLabelsModified for what changed.
  std::uint8_t* GetLabels() { return this->Labels.data(); }
  void MarkLabelsModified(const std::uint32_t* indices, std::size_t count);
  void MarkAllLabelsModified();
  /// Copies a prediction per point (GetPointCount() bytes) for the prediction and error modes;
  /// null drops it.
  void SetPrediction(const std::uint8_t* prediction);
  bool HasPrediction() const { return !this->Prediction.empty(); }

  /// RGB per class id and whether the class is drawn (alpha 0 = hidden): 4 * 256 bytes.
  void SetPalette(const std::uint8_t* rgbaPerClass);

  /// Points outside the region are not drawn (or drawn dimmed, ClipRegion::dimOutside); tested
  /// per vertex in the shader, so changing it costs no upload.
  void SetClip(const trestle::ClipRegion& region);
  /// Draws only the points whose label is `truth` (-1: any) and whose prediction is `predicted`
  /// (-1: any; ignored without a prediction): a cell of the confusion matrix.
  void SetCellFilter(int truth, int predicted)
  {
    this->FilterTruth = truth;
    this->FilterPrediction = predicted;
    this->Modified();
  }

  /// Point indices drawn in budget mode (sorted ascending for memory locality).
  void SetSubset(std::vector<std::uint32_t> indices);
  std::size_t GetSubsetSize() const { return this->Subset.size(); }
  /// Budget mode draws only the subset; otherwise every point.
  void SetDrawSubset(bool subset);
  bool GetDrawSubset() const { return this->DrawSubset; }

  void SetPointSize(float size);
  float GetPointSize() const { return this->PointSize; }

  /// Points drawn by the last frame and when its draw call was issued (for the benchmarks).
  std::size_t GetLastDrawnCount() const { return this->LastDrawnCount; }
  std::chrono::steady_clock::time_point GetLastDrawIssued() const { return this->LastDrawIssued; }
  /// Frames drawn since the mapper was made (tests check that one event draws one frame).
  std::uint64_t GetFrameCount() const { return this->FrameCount; }
  /// Bytes of colour and label data uploaded by the last frame (0 when nothing changed).
  std::size_t GetLastUploadBytes() const { return this->LastUploadBytes; }

  double* GetBounds() override;
  void GetBounds(double bounds[6]) override { vtkMapper::GetBounds(bounds); }
  void Render(vtkRenderer* renderer, vtkActor* actor) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
  PointCloudMapper();
  ~PointCloudMapper() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;

private:
  PointCloudMapper(const PointCloudMapper&) = delete;
  void operator=(const PointCloudMapper&) = delete;

  void UploadBuffers();
  void UploadLabels();
  void BindAttributes(vtkShaderProgram* program);

  // Colour uploads are tracked in blocks of points: a stroke touches few blocks, and contiguous
  // dirty blocks go up in one glBufferSubData.
  static constexpr std::size_t kBlockPoints = 1 << 15;

  const float* Xyz = nullptr;
  std::size_t Count = 0;
  trestle::Array<std::uint8_t> Colors;
  std::vector<std::uint8_t> DirtyBlocks;
  bool AnyDirty = false;
  // Labels go up in blocks of 4 KiB: a stroke's scattered points touch little else.
  static constexpr std::size_t kLabelBlockPoints = 1 << 12;
  trestle::Array<std::uint8_t> Labels;
  std::vector<std::uint8_t> DirtyLabelBlocks;
  bool AnyLabelDirty = false;
  bool LabelsAllocated = false;
  trestle::Array<std::uint8_t> Prediction;
  bool PredictionUploaded = false;
  ColorSource Source = ColorSource::Rgba;
  float Palette[256][4] = {};
  struct ClipUniforms
  {
    int shape = 0; ///< 0 none, 1 box, 2 slab (as the shader reads it)
    float min[3] = { 0, 0, 0 }, max[3] = { 0, 0, 0 }, normal[3] = { 0, 0, 1 };
    float range[2] = { 0, 0 };
    bool invert = false, dim = false;
  } Clip;
  int FilterTruth = -1, FilterPrediction = -1;

  std::vector<std::uint32_t> Subset;
  bool DrawSubset = false;
  float PointSize = 2.0f;

  bool PositionsUploaded = false;
  bool ColorsAllocated = false;
  bool SubsetUploaded = false;
  vtkNew<vtkOpenGLBufferObject> PositionBuffer;
  vtkNew<vtkOpenGLBufferObject> ColorBuffer;
  vtkNew<vtkOpenGLBufferObject> SubsetBuffer;
  vtkNew<vtkOpenGLBufferObject> LabelBuffer;
  vtkNew<vtkOpenGLBufferObject> PredictionBuffer;
  vtkNew<vtkOpenGLVertexArrayObject> VertexArray;
  vtkShaderProgram* BoundProgram = nullptr;

  std::size_t LastDrawnCount = 0;
  std::uint64_t FrameCount = 0;
  std::size_t LastUploadBytes = 0;
  std::chrono::steady_clock::time_point LastDrawIssued{};
};

} // namespace trestle::widgets
