// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSpectralWatermarkAlgorithm.h"

#include "swmControllerDistribution.h"
#include "swmPieceMerge.h"
#include "swmVTKBridge.h"

#include "swm/Parallel.h"
#include "swm/Types.h"

#include "vtkCharArray.h"
#include "vtkCommunicator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataObject.h"
#include "vtkDemandDrivenPipeline.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationKey.h"
#include "vtkInformationKeyLookup.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkVersionMacros.h"

#include <algorithm>
#include <map>
#include <new>
#include <string>
#include <vector>

namespace
{
void emptyOutputs(vtkAlgorithm* algorithm, vtkInformationVector* outputVector)
{
  for (int port = 0; port < algorithm->GetNumberOfOutputPorts(); ++port)
  {
    if (vtkDataObject* output = vtkDataObject::GetData(outputVector, port))
    {
      output->Initialize();
    }
  }
}

/**
 * One input whole, from the pieces the ranks gathered: the one piece that is not empty, the
 * mesh when every rank that holds one holds a copy of the same mesh, or the pieces put back
 * together by their global ids; nullptr when every piece is empty. `why` gets what stops a
 * merge; `merged` says whether the pieces were put together.
 */
vtkSmartPointer<vtkPolyData> wholeInput(const std::vector<vtkSmartPointer<vtkDataObject>>& pieces,
  int ranks, std::string& why, bool& merged)
{
  merged = false;
  std::vector<vtkPolyData*> held;
  for (const auto& received : pieces)
  {
    auto* mesh = vtkPolyData::SafeDownCast(received);
    if (mesh && (mesh->GetNumberOfPoints() > 0 || mesh->GetNumberOfCells() > 0))
    {
      held.push_back(mesh);
    }
  }
  // Copies of one mesh on several ranks (ParaView's Clean leaves them) are that mesh.
  const auto copies = [&held]
  {
    return std::all_of(held.begin() + 1, held.end(),
      [&held](vtkPolyData* mesh) { return swm::bridge::sameMesh(held[0], mesh); });
  };
  if (held.size() <= 1 || copies())
  {
    return held.empty() ? nullptr : held[0];
  }
  // Watermarking each piece alone would give another watermark for every rank count; the pieces
  // are put back in the serial order instead, which needs their global ids.
  auto whole = vtkSmartPointer<vtkPolyData>::New();
  const std::string problem = swm::bridge::mergePiecesByGlobalIds(held, whole);
  if (!problem.empty())
  {
    why = "an input is spread over " + std::to_string(held.size()) + " of " +
      std::to_string(ranks) + " MPI ranks, and " + problem;
    return nullptr;
  }
  merged = true;
  return whole;
}

/**
 * Every rank's piece of one input onto rank 0, by rank; rank 0's own is left out (it keeps it as
 * it is). Each rank packs its piece before anything is sent, and every rank learns whether all
 * could, and whether rank 0 can take them all, so that a rank short of memory ends the gather
 * on every rank instead of leaving the others waiting. False, with `why`, when a piece could not
 * be sent or received.
 */
bool gatherPieces(vtkMultiProcessController* controller, vtkDataObject* piece,
  std::vector<vtkSmartPointer<vtkDataObject>>& pieces, std::string& why)
{
  const bool root = controller->GetLocalProcessId() == 0;
  const auto ranks = static_cast<size_t>(controller->GetNumberOfProcesses());
  vtkNew<vtkCharArray> packed;
  int packedHere = 1;
  try
  {
    packedHere = root || !piece || vtkCommunicator::MarshalDataObject(piece, packed);
  }
  catch (...)
  {
    packedHere = 0;
  }
  int packedEverywhere = 0;
  controller->AllReduce(&packedHere, &packedEverywhere, 1, vtkCommunicator::MIN_OP);
  if (!packedEverywhere)
  {
    why = "an MPI rank could not pack its piece of an input for rank 0 (its memory?)";
    return false;
  }
  const vtkIdType length = packed->GetNumberOfValues();
  std::vector<vtkIdType> lengths(ranks, 0);
  controller->Gather(&length, lengths.data(), 1, 0);
  std::vector<vtkIdType> offsets(ranks, 0);
  for (size_t r = 1; r < ranks; ++r)
  {
    offsets[r] = offsets[r - 1] + lengths[r - 1];
  }
  std::vector<char> all;
  int received = 1;
  try
  {
    all.resize(root ? static_cast<size_t>(offsets.back() + lengths.back()) : 0);
  }
  catch (...)
  {
    received = 0;
  }
  controller->Broadcast(&received, 1, 0);
  if (!received)
  {
    why = "there is not enough memory to gather the inputs onto one MPI rank";
    return false;
  }
  controller->GatherV(packed->GetPointer(0), all.data(), length, lengths.data(), offsets.data(), 0);
  pieces.assign(root ? ranks : 0, nullptr);
  for (size_t r = 1; r < pieces.size(); ++r)
  {
    auto mesh = vtkSmartPointer<vtkPolyData>::New();
    if (lengths[r] > 0)
    {
      vtkNew<vtkCharArray> bytes;
      bytes->SetArray(all.data() + offsets[r], lengths[r], 1); // not bytes' to free
      if (!vtkCommunicator::UnMarshalDataObject(bytes, mesh))
      {
        why = "MPI rank " + std::to_string(r) + " holds an input that is not a polygon mesh";
        return false;
      }
    }
    pieces[r] = mesh;
  }
  return true;
}

/// What ScatterOutputs() needs of a piece, kept between requests in place of the piece itself.
vtkSmartPointer<vtkPolyData> skeletonOf(vtkDataObject* received)
{
  auto skeleton = vtkSmartPointer<vtkPolyData>::New();
  if (auto* piece = vtkPolyData::SafeDownCast(received))
  {
    swm::bridge::keepStructure(piece, skeleton);
  }
  return skeleton;
}

/// Each rank's share of `output`, made from the skeletons of the pieces `whole` was merged from;
/// empty, with `why`, when the output does not keep the whole input's points and polygons.
std::vector<vtkSmartPointer<vtkPolyData>> sharesOf(
  const std::vector<vtkSmartPointer<vtkPolyData>>& skeletons, vtkPolyData* whole,
  vtkPolyData* output, std::string& why)
{
  std::vector<vtkSmartPointer<vtkPolyData>> shares;
  for (const auto& skeleton : skeletons)
  {
    auto share = vtkSmartPointer<vtkPolyData>::New();
    if (skeleton->GetNumberOfCells() > 0 ||
      (skeleton->GetPointData()->GetGlobalIds() &&
        skeleton->GetPointData()->GetGlobalIds()->GetNumberOfTuples() > 0))
    {
      why = swm::bridge::outputForPiece(skeleton, whole, output, share);
      if (!why.empty())
      {
        return {};
      }
    }
    else
    {
      share->GetFieldData()->ShallowCopy(output->GetFieldData()); // the filter's results
    }
    shares.push_back(share);
  }
  return shares;
}

/// The tag of the outputs' pieces sent from rank 0.
constexpr int outputPieceTag = 827461;
} // namespace

//------------------------------------------------------------------------------
/// On rank 0, an input that was put back together from the ranks' pieces, with what
/// ScatterOutputs() needs of each piece (its polygons, global ids and ghost flags), by rank.
struct vtkSpectralWatermarkAlgorithm::SpreadInput
{
  std::vector<vtkSmartPointer<vtkPolyData>> pieces;
  vtkSmartPointer<vtkPolyData> whole;
};

//------------------------------------------------------------------------------
struct vtkSpectralWatermarkAlgorithm::SharedInputs
{
  /// On rank 0, what was sent for each input, to tell when it changes; never dereferenced. The
  /// modification time is global, so a new object at an old address still counts as changed.
  struct Sent
  {
    const vtkDataObject* object = nullptr;
    vtkMTimeType time = 0;
  };
  std::vector<Sent> sent;
  /// On the other ranks, each input as last received; reused while rank 0's does not change, so
  /// that caches keyed on the input (the extraction's spectra) hit there too.
  std::vector<vtkSmartPointer<vtkPolyData>> received;
};

//------------------------------------------------------------------------------
vtkSpectralWatermarkAlgorithm::vtkSpectralWatermarkAlgorithm(
  const char* action, const char* abortedWork)
  : Action(action)
  , AbortedWork(abortedWork)
  , Shared(std::make_unique<SharedInputs>())
  , Gathered(std::make_unique<GatheredInputs>())
{
  // The stage a progress display names while it runs (the command line's, for one).
  this->SetProgressText(action);
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

//------------------------------------------------------------------------------
vtkSpectralWatermarkAlgorithm::~vtkSpectralWatermarkAlgorithm()
{
  this->SetController(nullptr);
}

//------------------------------------------------------------------------------
std::shared_ptr<const swm::Distribution> vtkSpectralWatermarkAlgorithm::GetWorkDistribution() const
{
  return this->WorkDistribution;
}

//------------------------------------------------------------------------------
int vtkSpectralWatermarkAlgorithm::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port > 0)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

//------------------------------------------------------------------------------
bool vtkSpectralWatermarkAlgorithm::ReportProgress(double fraction)
{
  this->UpdateProgress(fraction);
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 2, 20220823)
  return !this->CheckAbort();
#else
  return !this->GetAbortExecute();
#endif
}

//------------------------------------------------------------------------------
vtkTypeBool vtkSpectralWatermarkAlgorithm::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->FollowCompositeInput(request, inputVector, outputVector);
  const bool severalRanks = this->Controller && this->Controller->GetNumberOfProcesses() > 1;
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA()) && severalRanks)
  {
    if (this->CompositeInput.inputIsComposite)
    {
      // Refused on each rank alone, with no collective call: ranks that hold different blocks
      // would otherwise wait on each other. FollowCompositeInput() said why.
      emptyOutputs(this, outputVector);
      return 0;
    }
    return this->ProcessGathered(request, inputVector, outputVector);
  }
  return this->ProcessLocally(request, inputVector, outputVector);
}

//------------------------------------------------------------------------------
void vtkSpectralWatermarkAlgorithm::FollowCompositeInput(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // vtkCompositeDataPipeline runs a filter like this one once per block of a composite input.
  // The requests of one block show the block, not the composite data; they start with a
  // REQUEST_DATA_OBJECT whose output information carries SUPPRESS_RESET_PI (a protected key,
  // looked up by name). The requests around the blocks show the composite input itself.
  bool composite = false;
  for (int port = 0; port < this->GetNumberOfInputPorts(); ++port)
  {
    for (int c = 0; inputVector[port] && c < inputVector[port]->GetNumberOfInformationObjects();
         ++c)
    {
      composite = composite ||
        vtkCompositeDataSet::SafeDownCast(
          inputVector[port]->GetInformationObject(c)->Get(vtkDataObject::DATA_OBJECT()));
    }
  }
  CompositeInputState& state = this->CompositeInput;
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA_OBJECT()))
  {
    static vtkInformationKey* const blockKey =
      vtkInformationKeyLookup::Find("SUPPRESS_RESET_PI", "vtkCompositeDataPipeline");
    vtkInformation* output = outputVector->GetNumberOfInformationObjects() > 0
      ? outputVector->GetInformationObject(0)
      : nullptr;
    state.inBlock = blockKey && output && output->Has(blockKey);
  }
  if (composite)
  {
    // Said once per run over the blocks, where every rank passes whatever blocks it holds.
    const bool severalRanks = this->Controller && this->Controller->GetNumberOfProcesses() > 1;
    if (severalRanks && request->Has(vtkDemandDrivenPipeline::REQUEST_INFORMATION()) &&
      this->Controller->GetLocalProcessId() == 0)
    {
      this->Fail("on several MPI ranks each input must be a polygon mesh, not composite data "
                 "(multiblock): ParaView runs the filter once per block, and ranks that hold "
                 "different blocks would wait on each other; use Merge Blocks and Extract "
                 "Surface first");
    }
    state.inputIsComposite = true;
  }
  else if (!state.inBlock &&
    (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA_OBJECT()) ||
      request->Has(vtkDemandDrivenPipeline::REQUEST_INFORMATION())))
  {
    state.inputIsComposite = false; // a polygon mesh, outside any loop over blocks
  }
}

//------------------------------------------------------------------------------
/// Per gathered input, on every rank: the piece it gave last time; on rank 0, what that gave.
struct vtkSpectralWatermarkAlgorithm::GatheredInputs
{
  struct Last
  {
    const vtkDataObject* piece = nullptr; // never dereferenced
    vtkMTimeType time = 0;
    bool valid = false;
    // Rank 0: the input the filter was given (`input.whole`), with its pieces' structure when
    // it was put together from pieces.
    SpreadInput input;
    vtkMTimeType wholeTime = 0;
  };
  std::vector<Last> last;
};

//------------------------------------------------------------------------------
void vtkSpectralWatermarkAlgorithm::SetController(vtkMultiProcessController* controller)
{
  if (controller == this->Controller)
  {
    return;
  }
  vtkSetObjectBodyMacro(Controller, vtkMultiProcessController, controller);
  // What was gathered and sent belongs to the old processes.
  *this->Shared = SharedInputs{};
  *this->Gathered = GatheredInputs{};
}

//------------------------------------------------------------------------------
void vtkSpectralWatermarkAlgorithm::GatherInput(vtkInformation* info, size_t index,
  std::map<vtkInformation*, SpreadInput>& spread, std::string& unmerged)
{
  vtkMultiProcessController* controller = this->Controller;
  const bool root = controller->GetLocalProcessId() == 0;
  std::vector<GatheredInputs::Last>& lasts = this->Gathered->last;
  lasts.resize(std::max(lasts.size(), index + 1));
  GatheredInputs::Last& last = lasts[index];
  vtkDataObject* piece = info->Get(vtkDataObject::DATA_OBJECT());
  // When no rank's piece changed, rank 0 gives the filter the same object as last time, so
  // that its caches (the extraction's spectra) hit for a spread input too, and nothing is sent.
  // The merged mesh counts too: it shares arrays with outputs that stay whole on rank 0.
  const int same = last.valid && last.piece == piece && piece && last.time == piece->GetMTime() &&
    (!last.input.whole || last.input.whole->GetMTime() == last.wholeTime);
  int everySame = 0;
  controller->AllReduce(&same, &everySame, 1, vtkCommunicator::MIN_OP);
  if (!everySame)
  {
    last = GatheredInputs::Last{};
    last.piece = piece;
    last.time = piece ? piece->GetMTime() : 0;
    // Rank 0 keeps its own piece as it is: a copy of it, the whole mesh in the usual case,
    // would defeat the filters' caches.
    std::vector<vtkSmartPointer<vtkDataObject>> pieces;
    std::string why;
    const bool sent = gatherPieces(controller, piece, pieces, why);
    if (!sent && unmerged.empty())
    {
      unmerged = why;
    }
    try
    {
      if (root && unmerged.empty())
      {
        pieces[0] = piece;
        bool merged = false;
        last.input.whole = wholeInput(pieces, controller->GetNumberOfProcesses(), unmerged, merged);
        last.wholeTime = last.input.whole ? last.input.whole->GetMTime() : 0;
        for (size_t r = 0; merged && r < pieces.size(); ++r)
        {
          last.input.pieces.push_back(skeletonOf(pieces[r]));
        }
      }
    }
    catch (const std::bad_alloc&)
    {
      unmerged = "there is not enough memory to gather the inputs onto one MPI rank";
    }
    catch (const std::exception& e)
    {
      unmerged = e.what();
    }
    // Good for reuse once this rank's piece went to rank 0, and on rank 0 once the input is
    // whole; the reduction above makes every rank gather again when one entry is not.
    last.valid = sent && (!root || unmerged.empty());
  }
  if (root && last.valid)
  {
    if (last.input.whole && last.input.whole != piece)
    {
      info->Set(vtkDataObject::DATA_OBJECT(), last.input.whole);
    }
    if (!last.input.pieces.empty())
    {
      spread[info] = last.input;
    }
  }
}

//------------------------------------------------------------------------------
vtkTypeBool vtkSpectralWatermarkAlgorithm::ProcessGathered(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkMultiProcessController* controller = this->Controller;
  // Every rank gathers every input onto rank 0, in the same order, so the collective calls
  // match; the pipeline runs this request on all ranks together. Nothing below throws past
  // here, so no rank leaves the others waiting.
  const bool root = controller->GetLocalProcessId() == 0;
  // The ranks' errors are reported once, by rank 0, with the ranks that gave them; collecting
  // ends with this request however it ends.
  this->CollectingErrors = true;
  struct EndCollecting
  {
    vtkSpectralWatermarkAlgorithm* filter;
    ~EndCollecting() { filter->CollectingErrors = false; }
  } endCollecting{ this };
  // The inputs as the pipeline gave them, by information object (two ports can share one).
  std::map<vtkInformation*, vtkSmartPointer<vtkDataObject>> originals;
  std::vector<vtkInformation*> gathered;         // the inputs in port order, each once
  std::string unmerged;                          // why the inputs cannot be put together on rank 0
  std::map<vtkInformation*, SpreadInput> spread; // rank 0's merged inputs, for ScatterOutputs()
  for (int port = 0; port < this->GetNumberOfInputPorts(); ++port)
  {
    for (int c = 0; inputVector[port] && c < inputVector[port]->GetNumberOfInformationObjects();
         ++c)
    {
      vtkInformation* info = inputVector[port]->GetInformationObject(c);
      if (originals.count(info))
      {
        continue; // gathered already for another port; every rank sees the same pipeline
      }
      originals[info] = info->Get(vtkDataObject::DATA_OBJECT());
      gathered.push_back(info);
      this->GatherInput(info, gathered.size() - 1, spread, unmerged);
    }
  }
  int failed = unmerged.empty() ? 0 : 1;
  controller->Broadcast(&failed, 1, 0);
  int result = 1;
  if (failed)
  {
    if (root)
    {
      this->Fail(unmerged);
    }
    result = 0;
  }
  else if (this->SharesWorkAcrossRanks)
  {
    result = this->ProcessShared(request, inputVector, outputVector, gathered);
  }
  else if (root)
  {
    result = this->ProcessLocally(request, inputVector, outputVector);
  }
  for (const auto& [info, original] : originals)
  {
    if (info->Get(vtkDataObject::DATA_OBJECT()) != original)
    {
      info->Set(vtkDataObject::DATA_OBJECT(), original);
    }
  }
  // Every rank ends the request alike, failed where any rank failed, so that the pipeline stays
  // in step: a rank whose filter failed would skip the next filter's collective calls.
  int everyResult = 0;
  controller->AllReduce(&result, &everyResult, 1, vtkCommunicator::MIN_OP);
  this->ReportCollectedErrors();
  if (everyResult)
  {
    this->ScatterOutputs(inputVector, outputVector, spread);
  }
  else
  {
    emptyOutputs(this, outputVector);
  }
  return everyResult;
}

//------------------------------------------------------------------------------
int vtkSpectralWatermarkAlgorithm::GetInputPortKeptByOutput(int)
{
  return -1;
}

//------------------------------------------------------------------------------
void vtkSpectralWatermarkAlgorithm::ScatterOutputs(vtkInformationVector** inputVector,
  vtkInformationVector* outputVector, const std::map<vtkInformation*, SpreadInput>& spread)
{
  vtkMultiProcessController* controller = this->Controller;
  const bool root = controller->GetLocalProcessId() == 0;
  for (int port = 0; port < this->GetNumberOfOutputPorts(); ++port)
  {
    vtkDataObject* output = vtkDataObject::GetData(outputVector, port);
    // Rank 0 makes every rank's share before any is sent, so that a failure leaves the output
    // whole on rank 0, as without a spread input.
    std::vector<vtkSmartPointer<vtkPolyData>> shares;
    std::string why;
    const int inputPort = this->GetInputPortKeptByOutput(port);
    if (root && inputPort >= 0 && inputPort < this->GetNumberOfInputPorts() &&
      inputVector[inputPort] && inputVector[inputPort]->GetNumberOfInformationObjects() > 0)
    {
      const auto found = spread.find(inputVector[inputPort]->GetInformationObject(0));
      auto* mesh = vtkPolyData::SafeDownCast(output);
      if (found != spread.end() && mesh)
      {
        try
        {
          shares = sharesOf(found->second.pieces, found->second.whole, mesh, why);
        }
        catch (const std::bad_alloc&)
        {
          shares.clear();
          why = "there is not enough memory to split it";
        }
        catch (const std::exception& e)
        {
          shares.clear();
          why = e.what();
        }
        if (!shares.empty() &&
          shares.size() != static_cast<size_t>(controller->GetNumberOfProcesses()))
        {
          shares.clear();
          why = "its input was split over another number of MPI ranks";
        }
      }
    }
    int scatter = shares.empty() ? 0 : 1;
    controller->Broadcast(&scatter, 1, 0);
    if (!scatter)
    {
      if (!root && output)
      {
        output->Initialize();
      }
      if (!why.empty())
      {
        vtkWarningMacro("Output " << port << " stays whole on MPI rank 0, not in the input's "
                                  << "pieces: " << why << ".");
      }
      continue;
    }
    if (root)
    {
      for (int rank = 1; rank < controller->GetNumberOfProcesses(); ++rank)
      {
        controller->Send(shares[static_cast<size_t>(rank)], rank, outputPieceTag);
      }
      output->ShallowCopy(shares[0]);
    }
    else if (!controller->Receive(output, 0, outputPieceTag))
    {
      output->Initialize();
      vtkErrorMacro("Output " << port << ": this MPI rank did not receive its piece.");
    }
  }
}

//------------------------------------------------------------------------------
vtkTypeBool vtkSpectralWatermarkAlgorithm::ProcessShared(vtkInformation* request,
  vtkInformationVector** inputVector, vtkInformationVector* outputVector,
  const std::vector<vtkInformation*>& inputs)
{
  vtkMultiProcessController* controller = this->Controller;
  const bool root = controller->GetLocalProcessId() == 0;
  SharedInputs& shared = *this->Shared;
  shared.sent.resize(inputs.size());
  shared.received.resize(inputs.size());
  vtkNew<vtkPolyData> nothing;
  // Every rank takes part in every broadcast below, whatever happens to it, and says at the end
  // whether it has its inputs.
  bool received = true;
  for (size_t j = 0; j < inputs.size(); ++j)
  {
    vtkDataObject* object = inputs[j]->Get(vtkDataObject::DATA_OBJECT());
    int unchanged = 0;
    if (root)
    {
      object = object ? object : nothing.Get();
      unchanged = shared.sent[j].object == object && shared.sent[j].time == object->GetMTime();
    }
    controller->Broadcast(&unchanged, 1, 0);
    if (unchanged && !root)
    {
      received = received && shared.received[j] != nullptr;
    }
    else if (!unchanged)
    {
      auto copy = root ? vtkSmartPointer<vtkPolyData>() : vtkSmartPointer<vtkPolyData>::New();
      try
      {
        received = controller->Broadcast(root ? object : copy.Get(), 0) && received;
      }
      catch (const std::exception&)
      {
        received = false;
      }
      shared.sent[j] =
        root ? SharedInputs::Sent{ object, object->GetMTime() } : SharedInputs::Sent{};
      shared.received[j] = received ? copy : nullptr;
    }
    if (!root)
    {
      inputs[j]->Set(vtkDataObject::DATA_OBJECT(), shared.received[j]);
    }
  }
  // Every rank runs the same filter on the same inputs, so every rank reaches the same
  // collective calls; one that fails before them ends the run (swm::finishCollectiveRun()), and
  // the others, meeting its end there, fail too rather than wait for it.
  this->WorkDistribution = std::make_shared<const swm::bridge::ControllerDistribution>(controller);
  vtkTypeBool result = 0;
  try
  {
    swm::Execution everyRank;
    everyRank.distribution = this->WorkDistribution;
    if (swm::onEveryProcess(everyRank, received))
    {
      result = this->ProcessLocally(request, inputVector, outputVector);
    }
    else
    {
      // Everything is sent again next time, so that no rank keeps a copy it did not receive.
      shared.sent.assign(shared.sent.size(), SharedInputs::Sent{});
      emptyOutputs(this, outputVector);
      this->Fail(received ? "another MPI rank could not receive the inputs"
                          : "this MPI rank could not receive the inputs from rank 0");
    }
  }
  catch (...)
  {
    shared.sent.assign(shared.sent.size(), SharedInputs::Sent{});
    emptyOutputs(this, outputVector);
    this->Fail("the MPI ranks could not agree on the inputs");
  }
  try
  {
    swm::finishCollectiveRun(*this->WorkDistribution);
  }
  catch (...)
  {
    result = 0;
  }
  this->WorkDistribution.reset();
  return result;
}

//------------------------------------------------------------------------------
vtkTypeBool vtkSpectralWatermarkAlgorithm::ProcessLocally(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // The core throws on what it cannot do; nothing above RequestData() holds state to unwind.
  // A failed request leaves no partial output behind.
  try
  {
    return this->Superclass::ProcessRequest(request, inputVector, outputVector);
  }
  catch (const swm::Aborted&)
  {
    return this->FinishAborted(outputVector);
  }
  catch (const swm::OtherProcessStopped& e)
  {
    emptyOutputs(this, outputVector);
    // The rank that stopped first says why (ReportCollectedErrors()); this is said only where
    // none did, as when that rank's user aborted it.
    if (this->CollectingErrors)
    {
      this->CollectedFallback = e.what();
      return 0;
    }
    return this->Fail(e.what());
  }
  catch (const std::bad_alloc&)
  {
    emptyOutputs(this, outputVector);
    return this->Fail("there is not enough memory");
  }
  catch (const std::exception& e)
  {
    emptyOutputs(this, outputVector);
    return this->Fail(e.what());
  }
}

//------------------------------------------------------------------------------
void vtkSpectralWatermarkAlgorithm::BroadcastFromRankZero(std::string& text)
{
  swm::Execution everyRank;
  everyRank.distribution = this->WorkDistribution;
  text = swm::fromProcessZero(everyRank, text);
}

//------------------------------------------------------------------------------
int vtkSpectralWatermarkAlgorithm::Fail(const std::string& why)
{
  if (this->CollectingErrors)
  {
    this->CollectedError = this->CollectedError.empty() ? why : this->CollectedError;
    return 0;
  }
  vtkErrorMacro("Cannot " << this->Action << ": " << why << ".");
  return 0;
}

//------------------------------------------------------------------------------
void vtkSpectralWatermarkAlgorithm::ReportCollectedErrors()
{
  vtkMultiProcessController* controller = this->Controller;
  const int ranks = controller->GetNumberOfProcesses();
  const bool root = controller->GetLocalProcessId() == 0;
  this->CollectingErrors = false;
  // A reason, or else a fallback marked by a leading '-', which rank 0 reports only when no
  // rank gave a reason.
  const std::string mine = !this->CollectedError.empty() ? "+" + this->CollectedError
    : !this->CollectedFallback.empty()                   ? "-" + this->CollectedFallback
                                                         : std::string();
  this->CollectedError.clear();
  this->CollectedFallback.clear();
  const int length = static_cast<int>(mine.size());
  std::vector<int> lengths(static_cast<size_t>(ranks), 0);
  controller->Gather(&length, lengths.data(), 1, 0);
  std::vector<vtkIdType> counts(lengths.begin(), lengths.end());
  std::vector<vtkIdType> offsets(static_cast<size_t>(ranks), 0);
  for (size_t r = 1; r < offsets.size(); ++r)
  {
    offsets[r] = offsets[r - 1] + counts[r - 1];
  }
  std::string all(root ? static_cast<size_t>(offsets.back() + counts.back()) : 0, '\0');
  controller->GatherV(mine.data(), &all[0], length, counts.data(), offsets.data(), 0);
  if (!root)
  {
    return;
  }
  // Each distinct reason once, with the ranks that gave it when they do not all agree.
  std::map<std::string, std::vector<int>> ranksOf;
  std::map<std::string, std::vector<int>> fallbacks;
  for (int r = 0; r < ranks; ++r)
  {
    const auto count = static_cast<size_t>(counts[static_cast<size_t>(r)]);
    if (count > 1)
    {
      const size_t at = static_cast<size_t>(offsets[static_cast<size_t>(r)]);
      (all[at] == '+' ? ranksOf : fallbacks)[all.substr(at + 1, count - 1)].push_back(r);
    }
  }
  if (ranksOf.empty())
  {
    ranksOf = std::move(fallbacks);
  }
  for (const auto& [why, where] : ranksOf)
  {
    std::string which;
    if (ranksOf.size() > 1 || static_cast<int>(where.size()) < ranks)
    {
      which = where.size() == 1 ? " (MPI rank " : " (MPI ranks ";
      for (size_t k = 0; k < where.size(); ++k)
      {
        which += (k > 0 ? ", " : "") + std::to_string(where[k]);
      }
      which += ")";
    }
    vtkErrorMacro("Cannot " << this->Action << ": " << why << which << ".");
  }
}

//------------------------------------------------------------------------------
bool vtkSpectralWatermarkAlgorithm::ReadSurface(
  vtkPolyData* mesh, const char* role, swm::SurfaceMesh& surface, bool withPolygons)
{
  if (!mesh)
  {
    this->Fail(std::string("there is no ") + role);
    return false;
  }
  if (mesh->GetNumberOfPoints() == 0)
  {
    this->Fail(std::string("the ") + role + " is empty: it has no points" +
      (mesh->GetNumberOfPolys() == 0 ? " and no polygons" : ""));
    return false;
  }
  std::string why = swm::bridge::describeMissingPolygons(mesh);
  if (why.empty() && swm::bridge::getFinitePoints(mesh, surface.points, why))
  {
    why = swm::bridge::describeZeroArea(mesh, surface.points);
    surface.polygons =
      why.empty() && withPolygons ? swm::bridge::getPolygons(mesh) : swm::PolygonList();
  }
  if (!why.empty())
  {
    this->Fail(std::string("the ") + role + " is not a usable surface: " + why);
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
int vtkSpectralWatermarkAlgorithm::FinishAborted(vtkInformationVector* outputVector)
{
  vtkWarningMacro(<< this->AbortedWork << " was aborted.");
  emptyOutputs(this, outputVector);
  return 1;
}

//------------------------------------------------------------------------------
void vtkSpectralWatermarkAlgorithm::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "Controller: " << static_cast<void*>(this->Controller) << "\n";
  os << indent << "SharesWorkAcrossRanks: " << this->SharesWorkAcrossRanks << "\n";
}
