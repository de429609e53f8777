// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSpectralWatermarkExtract
 * @brief   Reads the watermark of a suspect mesh and tells whether it carries one.
 *
 * vtkSpectralWatermarkExtract implements the extraction of Ohbuchi, Mukaiyama and Takahashi
 * (2002), section 2.3, with a detection test. Input port 0 is the reference (port 1 of
 * vtkSpectralWatermarkEmbed, or a reference file); input port 1 is the suspect, which must have
 * the reference's points (in number) and cells, for example after vtkConnectivityResample.
 *
 * For each reference patch the suspect's and the reference's coordinates are projected onto
 * the reference patch's eigenbasis, the coefficient changes are correlated with the key's chip
 * sequences over each channel bit's chips and the three axes, and the patches' correlations are
 * summed, each weighted by the share of its vertices that were really sampled (the suspect's
 * point array `ResampleHit`, when present). The reference's channel code decodes the payload from
 * those sums: under repetition each bit is the sign of its sum, and under the convolutional code
 * a soft-decision Viterbi search finds the most likely payload. With a checksum, the decoder lists
 * the ListSize most likely payloads and the first whose checksum matches is read (CRC-aided list
 * decoding).
 *
 * Detection: without this key's watermark the chips are fair coin flips given the data, so the
 * sum of squared normalised channel-bit correlations is dominated by a chi-square variable, and
 * each payload of the decoder's list matches its checksum with probability 2^-16 independently
 * of it; the stated false-alarm probability bounds both (see swm::extractWatermark), and the
 * watermark is detected when it is at most FalseAlarmThreshold (default 1e-6).
 *
 * Output port 0 is the suspect with the point array `WatermarkResidual` (|suspect - reference|
 * on patch vertices, 0 elsewhere; the active scalars). Output port 1 is a vtkTable with one row
 * per payload bit (the message, then its checksum): `Bit`, `Value`, `Checksum` (1 for a checksum
 * bit), `Correlation`, `Confidence` and `ZScore`. Both carry the field data `Message`
 * (hexadecimal), `Bits`, `Detected`, `Verified`, `DetectionScore`, `DetectionStatistic`,
 * `FalseAlarmProbability`, `Log10FalseAlarmProbability`, `FalseAlarmThreshold`, `ListRank`
 * (where in the decoder's list the payload whose checksum matched was found: 0 for the most
 * likely, -1 when none matched or the reference has no checksum), `PatchCorrelation` and
 * `PatchCoverage`, and `BitErrors` when an ExpectedMessage is set.
 *
 * With an ExpectedMessage, and some patch sampled, they also carry the channel that message
 * went through (swm::measureChannel()): `ChannelGain` (the share of the embedded amplitude left,
 * below 1 even untouched: see swm::ChannelMeasurement::gain), `ChannelNoise` (the noise on the
 * band's coefficients over the amplitude), `ChannelEbN0dB` (energy per message bit over the noise
 * density; no code reads a message below -1.59 dB), `ChannelCapacityBits` (what a Gaussian channel
 * of that gain and noise carries over the band, with any code: below the message's bits, the
 * message is out of reach) and, over four equal parts of the band from the lowest frequencies up,
 * `ChannelPartGain` and `ChannelPartSNR`.
 *
 * `Detected` (1 or 0) says whether the suspect carries this key's watermark, at the stated
 * false-alarm probability. `Verified` (1 or 0) says whether, besides, the decoded checksum
 * matches the decoded message, so the message is right bit for bit (up to a chance of about
 * ListSize x 2^-16 when the most likely payload is wrong); it
 * is always 0 for references without a checksum (the paper's method, and references made before
 * checksums). Detected but not verified is still evidence of the watermark; its message holds
 * errors.
 *
 * The eigen-solves depend only on the reference: they are kept (up to 1 GiB) and reused for
 * every suspect, key and threshold until the reference changes. The key comes from Key or
 * KeyFile (see vtkSpectralWatermarkKeyedAlgorithm).
 *
 * @sa vtkSpectralWatermarkEmbed vtkConnectivityResample vtkSpectralWatermarkKeyedAlgorithm
 */

#ifndef vtkSpectralWatermarkExtract_h
#define vtkSpectralWatermarkExtract_h

#include "SpectralWatermarkFiltersModule.h" // For export macro
#include "vtkSpectralWatermarkKeyedAlgorithm.h"

#include <memory> // For std::unique_ptr

class vtkTable;

class SPECTRALWATERMARKFILTERS_EXPORT vtkSpectralWatermarkExtract
  : public vtkSpectralWatermarkKeyedAlgorithm
{
public:
  ///@{
  /**
   * Standard methods for instantiation and type information.
   */
  static vtkSpectralWatermarkExtract* New();
  vtkTypeMacro(vtkSpectralWatermarkExtract, vtkSpectralWatermarkKeyedAlgorithm);
  ///@}
  /// Prints the parameters; the key is never printed.
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The reference (input port 0) and the suspect (input port 1).
   */
  void SetReferenceConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(0, output); }
  void SetReferenceData(vtkDataObject* reference) { this->SetInputData(0, reference); }
  void SetSuspectConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetSuspectData(vtkDataObject* suspect) { this->SetInputData(1, suspect); }
  ///@}

  /**
   * The per-bit table of output port 1.
   */
  vtkTable* GetBitTable();

  ///@{
  /**
   * The message the owner expects to find (0x... or 0b...), optional. When set, the outputs
   * also carry the field `BitErrors`: the number of bits that differ from it.
   */
  vtkSetStringMacro(ExpectedMessage);
  vtkGetStringMacro(ExpectedMessage);
  ///@}

  ///@{
  /**
   * The largest false-alarm probability at which a watermark is declared detected.
   * Default 1e-6.
   */
  vtkSetClampMacro(FalseAlarmThreshold, double, 0.0, 1.0);
  vtkGetMacro(FalseAlarmThreshold, double);
  ///@}

  ///@{
  /**
   * How many of the most likely payloads the decoder lists for the checksum to choose from, 1
   * to 64; default 16 (swm::DefaultListSize). The first whose checksum matches is read, and the
   * most likely one when none does. A longer list reads weaker watermarks, but lets a wrong
   * payload pass its checksum more often (about ListSize x 2^-16 of the reads whose most
   * likely payload is wrong), and costs the false-alarm bound a factor of up to ListSize x (1 +
   * 1/2 + ... + 1/ListSize) when the match is far down the list. 1 is plain maximum-likelihood
   * decoding. References without a checksum read the most likely payload.
   */
  vtkSetClampMacro(ListSize, int, 1, 64);
  vtkGetMacro(ListSize, int);
  ///@}

  ///@{
  /**
   * Whether to remove, before correlating, the part of each coefficient change that a smooth
   * linear filter of the reference's own shape explains (smoothing, a residual rotation or
   * scale). The paper's detector does not; it is on by default, and the false-alarm bound holds
   * either way. See swm::removeShapeResponse.
   */
  vtkSetMacro(RemoveShapeResponse, bool);
  vtkGetMacro(RemoveShapeResponse, bool);
  vtkBooleanMacro(RemoveShapeResponse, bool);
  ///@}

  ///@{
  /**
   * METHOD_FROM_REFERENCE (the default) reads the reference with the method it records. Naming
   * METHOD_SPECTRAL_WATERMARK or METHOD_OHBUCHI2002 makes extraction fail for a reference made
   * with the other, so that a reference is never read with the wrong method. The paper's method
   * never removes the shape response.
   */
  vtkSetClampMacro(Method, int, METHOD_FROM_REFERENCE, METHOD_OHBUCHI2002);
  vtkGetMacro(Method, int);
  ///@}

  ///@{
  /**
   * Choices in which to follow the paper rather than the Method: swm::departureName()s
   * separated by commas, e.g. "chip-interleaving,synthesis-window" (see swm::Departure and the
   * README's table). Empty (the default) for none. Shape-response and patch-weights are this
   * filter's; the layout's are read from the reference, and naming one the reference departs from
   * is an error. The benchmark's ablation turns each departure off this way.
   */
  vtkSetStringMacro(PaperChoices);
  vtkGetStringMacro(PaperChoices);
  ///@}

protected:
  vtkSpectralWatermarkExtract();
  ~vtkSpectralWatermarkExtract() override;

  /**
   * Both ports take vtkPolyData. Port 1 is optional to the pipeline, so that a GUI can connect
   * the ports one at a time; RequestData reports a missing input.
   */
  int FillInputPortInformation(int port, vtkInformation* info) override;
  /**
   * Output port 0 is vtkPolyData, output port 1 a vtkTable.
   */
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  /**
   * Output port 0 is the suspect (input port 1) with `WatermarkResidual`.
   */
  int GetInputPortKeptByOutput(int outputPort) override;

  /**
   * Reads the suspect's watermark against the reference (see the class description).
   */
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  ///@{
  /**
   * The parameters; see their Set and Get methods.
   */
  char* ExpectedMessage = nullptr;
  double FalseAlarmThreshold = 1e-6;
  int ListSize = 16;
  bool RemoveShapeResponse = true;
  char* PaperChoices = nullptr;
  int Method = METHOD_FROM_REFERENCE;
  ///@}

private:
  vtkSpectralWatermarkExtract(const vtkSpectralWatermarkExtract&) = delete;
  void operator=(const vtkSpectralWatermarkExtract&) = delete;

  struct Cache;
  std::unique_ptr<Cache> Cached;
};

#endif
