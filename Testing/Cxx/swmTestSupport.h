// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#ifndef swmTestSupport_h
#define swmTestSupport_h

// Helpers shared by the filter tests: bundled meshes, and catching VTK's error messages.

#include "vtkMeshDistortion.h"
#include "vtkMeshFileReader.h"
#include "vtkSpectralWatermarkEmbed.h"
#include "vtkSpectralWatermarkExtract.h"
#include "vtkWatermarkPatchFilter.h"

#include "vtkAbstractArray.h"
#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"
#include "vtkVariant.h"
#include "vtkWeakPointer.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <string>

namespace swmtest
{

inline std::string dataFile(const std::string& name)
{
  return std::string(SWM_DATA_DIR) + "/" + name;
}

inline std::string testDataFile(const std::string& name)
{
  return std::string(SWM_TEST_DATA_DIR) + "/" + name;
}

/// Collects the error and warning messages an algorithm (and its executive) emit.
class MessageCatcher
{
public:
  explicit MessageCatcher(vtkAlgorithm* algorithm)
  {
    this->Errors = vtkSmartPointer<vtkCallbackCommand>::New();
    this->Errors->SetClientData(&this->ErrorText);
    this->Errors->SetCallback(append);
    this->Warnings = vtkSmartPointer<vtkCallbackCommand>::New();
    this->Warnings->SetClientData(&this->WarningText);
    this->Warnings->SetCallback(append);
    this->Algorithm = algorithm;
    this->Executive = algorithm->GetExecutive();
    this->ErrorTag = algorithm->AddObserver(vtkCommand::ErrorEvent, this->Errors);
    this->WarningTag = algorithm->AddObserver(vtkCommand::WarningEvent, this->Warnings);
    this->PipelineErrors = vtkSmartPointer<vtkCallbackCommand>::New();
    this->PipelineErrors->SetClientData(&this->PipelineErrorText);
    this->PipelineErrors->SetCallback(append);
    this->PipelineTag = this->Executive->AddObserver(vtkCommand::ErrorEvent, this->PipelineErrors);
  }
  /// The observers go with the catcher: the algorithm may outlive it.
  ~MessageCatcher()
  {
    if (this->Algorithm)
    {
      this->Algorithm->RemoveObserver(this->ErrorTag);
      this->Algorithm->RemoveObserver(this->WarningTag);
    }
    if (this->Executive)
    {
      this->Executive->RemoveObserver(this->PipelineTag);
    }
  }
  MessageCatcher(const MessageCatcher&) = delete;
  MessageCatcher& operator=(const MessageCatcher&) = delete;
  /// The algorithm's error messages; a failure its executive reported without any message
  /// of the algorithm's own shows as "(the pipeline failed)".
  std::string errors() const
  {
    return this->ErrorText.empty() && !this->PipelineErrorText.empty() ? "(the pipeline failed)"
                                                                       : this->ErrorText;
  }
  const std::string& warnings() const { return this->WarningText; }

private:
  static void append(vtkObject*, unsigned long, void* clientData, void* callData)
  {
    *static_cast<std::string*>(clientData) += static_cast<const char*>(callData);
  }
  std::string ErrorText;
  std::string PipelineErrorText;
  std::string WarningText;
  vtkSmartPointer<vtkCallbackCommand> Errors;
  vtkSmartPointer<vtkCallbackCommand> PipelineErrors;
  vtkSmartPointer<vtkCallbackCommand> Warnings;
  vtkWeakPointer<vtkAlgorithm> Algorithm;
  vtkWeakPointer<vtkExecutive> Executive;
  unsigned long ErrorTag = 0;
  unsigned long WarningTag = 0;
  unsigned long PipelineTag = 0;
};

inline vtkSmartPointer<vtkPolyData> readMesh(const std::string& path)
{
  auto reader = vtkSmartPointer<vtkMeshFileReader>::New();
  reader->SetFileName(path.c_str());
  MessageCatcher catcher(reader);
  reader->Update();
  EXPECT_EQ(catcher.errors(), "") << path;
  vtkSmartPointer<vtkPolyData> mesh = reader->GetOutput();
  return mesh;
}

/// A mesh after vtkWatermarkPatchFilter and vtkSpectralWatermarkEmbed.
struct Embedded
{
  vtkSmartPointer<vtkPolyData> patched;
  vtkSmartPointer<vtkPolyData> watermarked;
  vtkSmartPointer<vtkPolyData> reference;
  std::string errors;
  double seconds = 0.0;
};

/// Patches and embeds; `method` (a vtkSpectralWatermarkAlgorithm::Methods) and `paperChoices`
/// go to both filters, and `channelCode`, when not -1, to the embedding.
inline Embedded embed(vtkPolyData* mesh, vtkIdType patchSize, const char* key, const char* message,
  int chipRate, double strength, int threads = 0,
  int method = vtkSpectralWatermarkAlgorithm::METHOD_SPECTRAL_WATERMARK, int channelCode = -1,
  const char* paperChoices = nullptr)
{
  auto patches = vtkSmartPointer<vtkWatermarkPatchFilter>::New();
  patches->SetInputData(mesh);
  patches->SetPatchSize(patchSize);
  patches->SetMethod(method);
  patches->SetPaperChoices(paperChoices);
  patches->Update();
  auto filter = vtkSmartPointer<vtkSpectralWatermarkEmbed>::New();
  filter->SetInputConnection(patches->GetOutputPort());
  filter->SetKey(key);
  filter->SetMessage(message);
  filter->SetChipRate(chipRate);
  filter->SetStrength(strength);
  filter->SetNumberOfThreads(threads);
  filter->SetMethod(method);
  filter->SetPaperChoices(paperChoices);
  if (channelCode >= 0)
  {
    filter->SetChannelCode(channelCode);
  }
  MessageCatcher catcher(filter);
  const auto start = std::chrono::steady_clock::now();
  filter->Update();
  Embedded result;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.errors = catcher.errors();
  result.patched = patches->GetOutput();
  result.watermarked = filter->GetOutput(0);
  result.reference = filter->GetOutput(1);
  return result;
}

/// What vtkSpectralWatermarkExtract reported.
struct Extracted
{
  std::string message;
  std::string bits;
  bool detected = false;
  bool verified = false;
  double score = 0.0;
  double log10FalseAlarm = 0.0;
  std::string errors;
  double seconds = 0.0;
  vtkSmartPointer<vtkPolyData> output;
  vtkSmartPointer<vtkTable> table;
  /// Whether the extraction ran and gave a verdict: a failed one reads "not detected" too.
  bool ran = false;
};

inline Extracted readExtraction(vtkSpectralWatermarkExtract* filter, const MessageCatcher& catcher)
{
  Extracted result;
  result.errors = catcher.errors();
  result.output = filter->GetOutput(0);
  result.table = filter->GetBitTable();
  vtkFieldData* fields = result.output->GetFieldData();
  if (result.errors.empty() && fields->GetAbstractArray("Message"))
  {
    result.ran = true;
    result.message = fields->GetAbstractArray("Message")->GetVariantValue(0).ToString();
    result.bits = fields->GetAbstractArray("Bits")->GetVariantValue(0).ToString();
    result.detected = fields->GetArray("Detected")->GetTuple1(0) != 0;
    result.verified = fields->GetArray("Verified")->GetTuple1(0) != 0;
    result.score = fields->GetArray("DetectionScore")->GetTuple1(0);
    result.log10FalseAlarm = fields->GetArray("Log10FalseAlarmProbability")->GetTuple1(0);
  }
  return result;
}

/// Extracts; `method` is the filter's Method (a vtkSpectralWatermarkAlgorithm::Methods), and
/// `paperChoices` its PaperChoices.
inline Extracted extract(vtkPolyData* reference, vtkPolyData* suspect, const char* key,
  int threads = 0, int method = vtkSpectralWatermarkAlgorithm::METHOD_FROM_REFERENCE,
  const char* paperChoices = nullptr)
{
  auto filter = vtkSmartPointer<vtkSpectralWatermarkExtract>::New();
  filter->SetReferenceData(reference);
  filter->SetSuspectData(suspect);
  filter->SetKey(key);
  filter->SetNumberOfThreads(threads);
  filter->SetMethod(method);
  filter->SetPaperChoices(paperChoices);
  MessageCatcher catcher(filter);
  const auto start = std::chrono::steady_clock::now();
  filter->Update();
  Extracted result = readExtraction(filter, catcher);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

/// A null trial: the extraction ran, and found no watermark. Without the first check a failed
/// extraction, which also reads "not detected", would pass.
inline void expectNoDetection(const Extracted& found, const std::string& what)
{
  EXPECT_TRUE(found.ran) << what << ": the extraction did not run: " << found.errors;
  EXPECT_FALSE(found.detected) << what;
  EXPECT_FALSE(found.verified) << what;
}

/// RMS distance between corresponding points of two meshes with the same points.
inline double rmsPointDistance(vtkPolyData* a, vtkPolyData* b)
{
  EXPECT_EQ(a->GetNumberOfPoints(), b->GetNumberOfPoints());
  double sum = 0.0;
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    a->GetPoint(i, p);
    b->GetPoint(i, q);
    sum +=
      (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]);
  }
  return std::sqrt(sum / static_cast<double>(a->GetNumberOfPoints()));
}

/// Surface distances relative to the first mesh's bounding-box diagonal (vtkMeshDistortion).
struct Distances
{
  double mrms = -1.0;
  double hausdorff = -1.0;
};

inline Distances surfaceDistances(vtkPolyData* reference, vtkPolyData* other)
{
  auto filter = vtkSmartPointer<vtkMeshDistortion>::New();
  filter->SetReferenceData(reference);
  filter->SetDistortedData(other);
  filter->ComputeMSDM2Off();
  filter->Update();
  Distances d;
  vtkFieldData* fields = filter->GetOutput()->GetFieldData();
  if (fields->GetArray("MRMS") && fields->GetArray("Hausdorff"))
  {
    d.mrms = fields->GetArray("MRMS")->GetTuple1(0);
    d.hausdorff = fields->GetArray("Hausdorff")->GetTuple1(0);
  }
  return d;
}

/// Bit errors between a message written as 0x... or 0b... and a string of 0 and 1.
inline int bitErrors(const std::string& expectedMessage, const std::string& bits)
{
  std::string expected;
  if (expectedMessage.compare(0, 2, "0b") == 0)
  {
    expected = expectedMessage.substr(2);
  }
  else
  {
    for (size_t i = 2; i < expectedMessage.size(); ++i)
    {
      const char c = expectedMessage[i];
      const int v = (c >= '0' && c <= '9') ? c - '0' : (c | 0x20) - 'a' + 10;
      for (int b = 3; b >= 0; --b)
      {
        expected += ((v >> b) & 1) ? '1' : '0';
      }
    }
  }
  if (expected.size() != bits.size())
  {
    return static_cast<int>(std::max(expected.size(), bits.size()));
  }
  int errors = 0;
  for (size_t i = 0; i < bits.size(); ++i)
  {
    errors += expected[i] != bits[i] ? 1 : 0;
  }
  return errors;
}

} // namespace swmtest

#endif
