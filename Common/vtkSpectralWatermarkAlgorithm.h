// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSpectralWatermarkAlgorithm
 * @brief   The base of SpectralWatermark's filters: input checks, threads, progress, abort and
 *          errors, in one place.
 *
 * Every filter of SpectralWatermark converts its VTK inputs to the core's types, runs the
 * VTK-free core (namespace swm), and converts the result back. What they all share lives here,
 * as ttkAlgorithm does it for TTK:
 *
 * - **Input checks.** ReadSurface() turns a vtkPolyData into the core's surface after checking
 *   that the core can work on it: it has polygons, its cells name only points it has, its
 *   coordinates are finite, and its polygons have area. Anything else is refused with an error
 *   that names the input and says why ("Cannot embed: the input is not a usable surface: point
 *   17 has a coordinate that is not a finite number (nan).").
 * - **Threads.** NumberOfThreads, 0 for every core. No result depends on it.
 * - **Progress and abort.** ReportProgress() passes the core's progress on to UpdateProgress()
 *   and tells the core to stop once the user has aborted (CheckAbort(), or AbortExecute before
 *   VTK 9.2).
 * - **Errors.** The core reports bad input and impossible requests by throwing; ProcessRequest()
 *   catches that around RequestData() and fails the request with "Cannot <action>: <why>.". An
 *   abort is the user's wish, not a failure: the request then succeeds with empty outputs and a
 *   warning. Every message goes through vtkErrorMacro or vtkWarningMacro, where ParaView's
 *   output window, vtkMessageCollector (the command-line program and the Python helpers) and any
 *   other observer find it.
 * - **MPI ranks.** Under pvbatch or pvserver with several ranks, each filter gathers its inputs
 *   onto rank 0 and does its work there, and every rank ends each request as rank 0 does. For
 *   an input held by one rank, the other ranks' outputs are empty. The filters whose work is one
 * eigen-solve per patch (embedding and extraction) share it: rank 0 sends the gathered inputs to
 * every rank (those that changed since the last request), every rank runs the filter, and
 * swm::distributedFor() gives each rank a share of the patches, by size, and every rank every
 * patch's result. An input spread over several ranks (after RedistributeDataSet, for one) is put
 * back together in the order of its global point and cell ids, so with the ids of the whole mesh
 * (ParaView's Generate Global Ids before the redistribution) the result is the serial one, bit for
 * bit. Without global ids such an input is refused with an error, since watermarking each piece
 * alone would give another watermark for every rank count. An output that keeps such an input's
 *   points and polygons one for one (GetInputPortKeptByOutput()) goes back to the ranks as the
 *   input came: each rank gets its own piece of it, ghost cells included, so that ParaView's
 *   filters and rendering downstream stay parallel. Other outputs (a simplified mesh, a table)
 *   stay whole on rank 0. Composite inputs (multiblock) are refused on several ranks, by each
 *   rank alone: the pipeline runs the filter once per block, and ranks that hold different
 *   blocks would wait on each other. While no rank's piece changes, rank 0 gives the filter the
 * mesh it put together last time, and nothing is sent, so caches keyed on the input hit.
 *
 * @sa vtkMessageCollector vtkSpectralWatermarkKeyedAlgorithm
 */

#ifndef vtkSpectralWatermarkAlgorithm_h
#define vtkSpectralWatermarkAlgorithm_h

#include "SpectralWatermarkCommonModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include <map>    // For ScatterOutputs()
#include <memory> // For the distribution and the kept inputs
#include <string> // For Fail()
#include <vector> // For ProcessShared()

class vtkMultiProcessController;

#ifndef __VTK_WRAP__
namespace swm
{
class Distribution;
struct SurfaceMesh;
}
#endif

class SPECTRALWATERMARKCOMMON_EXPORT vtkSpectralWatermarkAlgorithm : public vtkPolyDataAlgorithm
{
public:
  ///@{
  /**
   * Standard methods for type information and printing.
   */
  vtkAbstractTypeMacro(vtkSpectralWatermarkAlgorithm, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;
  ///@}

  /**
   * Values of the `Method` property of the patch, embed, align and extract filters: whose
   * choices they follow (see swm::Method). METHOD_FROM_REFERENCE, for align and extract, follows
   * what the reference records.
   */
  enum Methods
  {
    METHOD_FROM_REFERENCE = -1,
    METHOD_SPECTRAL_WATERMARK = 0,
    METHOD_OHBUCHI2002 = 1
  };

  ///@{
  /**
   * Threads for the filter's work; 0 (the default) uses all cores. The result does not depend
   * on it.
   */
  vtkSetClampMacro(NumberOfThreads, int, 0, 1024);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /**
   * The processes the filter works with: by default the global controller when the filter is
   * made (pvbatch's and pvserver's MPI ranks). With several processes, RequestData() is
   * collective: the inputs are gathered onto process 0, which does the work or shares its
   * patches with the others (see the class description). nullptr makes every process work
   * alone on its own input.
   */
  virtual void SetController(vtkMultiProcessController* controller);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

#ifndef __VTK_WRAP__
  /**
   * The MPI ranks this request's per-patch work is spread over (see the class description), for
   * swm::Execution::distribution; nullptr when this process works alone.
   */
  std::shared_ptr<const swm::Distribution> GetWorkDistribution() const;
#endif

  /**
   * Reports `fraction` (0 to 1) of the filter's work done, and returns whether the work should
   * go on: false once the user has aborted the filter.
   */
  bool ReportProgress(double fraction);

  /**
   * Runs RequestData(), and turns what the core throws into the request's outcome: a failure
   * with "Cannot <action>: <why>." for bad input or an impossible request (and for running out
   * of memory), and an aborted run for the user's abort (see the class description).
   */
  vtkTypeBool ProcessRequest(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

protected:
  /**
   * `action` says what the filter does, for its messages: "embed" gives "Cannot embed: ..." and
   * "Embedding was aborted." comes from `abortedWork`, "Embedding".
   */
  vtkSpectralWatermarkAlgorithm(const char* action, const char* abortedWork);
  ~vtkSpectralWatermarkAlgorithm() override;

  /**
   * Every input port takes vtkPolyData. The ports after the first are optional to the
   * pipeline, so that a GUI can connect them one at a time; RequestData() reports a missing
   * input.
   */
  int FillInputPortInformation(int port, vtkInformation* info) override;

  /**
   * Reports "Cannot <action>: <why>." as an error and returns 0, for RequestData() to return.
   */
  int Fail(const std::string& why);

#ifndef __VTK_WRAP__
  /**
   * Copies `mesh`, which the filter takes on its `role` input ("input", "suspect", ...), into
   * the core's `surface` after the checks of the class description. False, after Fail() with
   * the reason, when the core cannot use it. Without `withPolygons`, the polygons are checked
   * but not copied: for a filter that only moves points (a scan's polygons are most of it).
   */
  bool ReadSurface(
    vtkPolyData* mesh, const char* role, swm::SurfaceMesh& surface, bool withPolygons = true);
#endif

  /**
   * Replaces `text` on every rank with rank 0's: for what only rank 0 can read (a file on its
   * node), while GetWorkDistribution() is set. Collective (swm::fromProcessZero(), which throws
   * when another rank has failed); nothing happens without it.
   */
  void BroadcastFromRankZero(std::string& text);

  /**
   * Ends a request the user aborted: a warning that the work was aborted, every output emptied,
   * and 1.
   */
  int FinishAborted(vtkInformationVector* outputVector);

  /// Threads; see SetNumberOfThreads().
  int NumberOfThreads = 0;
  /**
   * The input port whose points and polygons output port `outputPort` keeps one for one (the
   * points moved, or arrays added), or -1 (the default) for an output that does not. With an
   * input spread over MPI ranks, such an output goes back to the ranks in the input's pieces
   * (see the class description). Checked against the output's point and polygon counts.
   */
  virtual int GetInputPortKeptByOutput(int outputPort);
  /// See SetController().
  vtkMultiProcessController* Controller = nullptr;
  /// Whether the work is shared by every MPI rank rather than done on rank 0 alone: for the
  /// filters whose work goes through swm::distributedFor() (see the class description).
  bool SharesWorkAcrossRanks = false;

private:
  vtkSpectralWatermarkAlgorithm(const vtkSpectralWatermarkAlgorithm&) = delete;
  void operator=(const vtkSpectralWatermarkAlgorithm&) = delete;

  /// ProcessRequest() on this process alone, with the errors of the class description.
  vtkTypeBool ProcessLocally(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector);
  /// RequestData() with several MPI ranks: the inputs gathered onto rank 0, which does the work
  /// (see the class description).
  vtkTypeBool ProcessGathered(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector);

  /// Whether the pipeline runs this filter over the blocks of a composite input, for the
  /// refusal of such inputs on several MPI ranks.
  struct CompositeInputState
  {
    bool inputIsComposite = false;
    bool inBlock = false; // since a block's REQUEST_DATA_OBJECT, until the next one
  };
  CompositeInputState CompositeInput;
  /// Follows the requests to tell a run over a composite input's blocks (see the .cxx).
  void FollowCompositeInput(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector);
  struct SpreadInput;
  struct GatheredInputs;
  /// Gathers one input (the `index`th of the request) onto rank 0 and gives rank 0's filter the
  /// whole of it; the pieces are not sent again while no rank's piece changed. Collective.
  void GatherInput(vtkInformation* info, size_t index,
    std::map<vtkInformation*, SpreadInput>& spread, std::string& unmerged);
  /// After a gathered request: each output that keeps a spread input's points goes back to the
  /// ranks in that input's pieces; every other output stays on rank 0 alone. Collective.
  void ScatterOutputs(vtkInformationVector** inputVector, vtkInformationVector* outputVector,
    const std::map<vtkInformation*, SpreadInput>& spread);
  /// With SharesWorkAcrossRanks: rank 0's gathered inputs sent to every rank, which then all
  /// run the request with a work distribution.
  vtkTypeBool ProcessShared(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector, const std::vector<vtkInformation*>& inputs);

  /// After a gathered request: the reasons every rank gave Fail(), reported once by rank 0,
  /// each with the ranks that gave it unless all did. Collective.
  void ReportCollectedErrors();
  std::string Action;
  std::string AbortedWork;
  /// While a gathered request runs, Fail() keeps its reason here for ReportCollectedErrors(),
  /// and a rank that only met another's end keeps what it met.
  bool CollectingErrors = false;
  std::string CollectedError;
  std::string CollectedFallback;
  struct SharedInputs;
  /// What ProcessShared() sent or received last, per input, so unchanged inputs are not sent.
  std::unique_ptr<SharedInputs> Shared;
  /// What GatherInput() gathered last, per input.
  std::unique_ptr<GatheredInputs> Gathered;
  std::shared_ptr<const swm::Distribution> WorkDistribution;
};

#endif
