// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSpectralWatermarkEmbed
 * @brief   Embeds a keyed spread-spectrum watermark into the mesh spectra of a mesh's patches.
 *
 * vtkSpectralWatermarkEmbed implements the embedding of Ohbuchi, Mukaiyama and Takahashi (2002),
 * sections 2.2 to 2.4. Its input is the output of vtkWatermarkPatchFilter, or any mesh with the
 * point array `PatchId` and the field array `PatchCenterIds`. For each patch it computes the
 * lowest eigenvectors of the patch's Kirchhoff matrix (its mesh spectrum), appends a 16-bit
 * checksum (CRC-16) to the message so that extraction can verify it, encodes that payload with
 * the ChannelCode into channel bits, spreads them over the payload's bits times ChipRate
 * coefficients, maps each to +1/-1, multiplies it by a keyed pseudo-random +1/-1 sequence and by
 * alpha = Strength x (the longest edge of the model's bounding box), and adds the result to the
 * spectral coefficients of x, y and z from BandStart on. Every patch carries the whole message;
 * only patch vertices move, and the displacement fades out over each patch's two outer rings so
 * that patch borders leave no step.
 *
 * Output port 0, "Watermarked", is the mesh to publish: the input's points (moved) in the same
 * order, its cells and its arrays, with `Normals` recomputed where the input had them. It carries
 * nothing that reveals the key, the message or the patches: `PatchId`, `PatchCenterIds`,
 * `PatchSizes` and every watermark field are removed.
 *
 * Output port 1, "Reference", is the original mesh with `PatchId`, `PatchCenterIds` and the
 * field arrays extraction needs: `WatermarkFormatVersion`, `WatermarkMessageLength`,
 * `WatermarkChipRate`, `WatermarkBandStart`, `WatermarkBandLength`, `WatermarkStrength`,
 * `WatermarkAlpha`, `WatermarkMethod`, `WatermarkChecksumBits` and `WatermarkChannelCode`
 * (format version 4; a repeated payload writes version 3 without the last, and the paper's
 * method, which has no checksum, version 2 without the last two; a layout that mixes the
 * presets through PaperChoices writes version 5, with all of them and `WatermarkDepartures`).
 * It never holds the key; the owner keeps it with the key.
 *
 * The key comes from Key or KeyFile (see vtkSpectralWatermarkKeyedAlgorithm). The same input,
 * key and message give bit-identical outputs, run after run and for any NumberOfThreads.
 *
 * @sa vtkWatermarkPatchFilter vtkSpectralWatermarkExtract vtkSpectralWatermarkKeyedAlgorithm
 */

#ifndef vtkSpectralWatermarkEmbed_h
#define vtkSpectralWatermarkEmbed_h

#include "SpectralWatermarkFiltersModule.h" // For export macro
#include "vtkSpectralWatermarkKeyedAlgorithm.h"

class SPECTRALWATERMARKFILTERS_EXPORT vtkSpectralWatermarkEmbed
  : public vtkSpectralWatermarkKeyedAlgorithm
{
public:
  ///@{
  /**
   * Standard methods for instantiation and type information.
   */
  static vtkSpectralWatermarkEmbed* New();
  vtkTypeMacro(vtkSpectralWatermarkEmbed, vtkSpectralWatermarkKeyedAlgorithm);
  ///@}
  /// Prints the parameters; the key is never printed.
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The message: `0x` followed by hexadecimal digits (4 bits each) or `0b` followed by bits.
   * Required.
   */
  vtkSetStringMacro(Message);
  vtkGetStringMacro(Message);
  ///@}

  ///@{
  /**
   * How many spectral coefficients (per axis and patch) carry each bit. The default, 0, chooses
   * it from the smallest patch (swm::automaticChipRate()): the payload fills about the lowest 5%
   * of its spectrum, with 3 to 10 chips a bit. The payload (the message and its checksum)
   * times the chip rate must fit in the smallest patch's spectrum; the reference records the
   * rate used.
   */
  vtkSetClampMacro(ChipRate, int, 0, VTK_INT_MAX);
  vtkGetMacro(ChipRate, int);
  ///@}

  ///@{
  /**
   * The paper's beta: the chip amplitude as a fraction of the longest edge of the model's
   * bounding box. Default 0.001.
   */
  vtkSetClampMacro(Strength, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Strength, double);
  ///@}

  ///@{
  /**
   * The visibility to embed at, instead of a strength: the MRMS of the watermarked mesh against
   * the input (see vtkMeshDistortion), as a fraction of the bounding-box diagonal; 0.00019 is
   * the geometric protocol of Wang et al. (2010). The watermark is embedded at Strength, then
   * its displacement is scaled until the MRMS is within 0.5% of the target, and the reference
   * records the strength that gives. Default 0: Strength is used as it is.
   */
  vtkSetClampMacro(TargetMRMS, double, 0.0, 1.0);
  vtkGetMacro(TargetMRMS, double);
  ///@}

  ///@{
  /**
   * The first spectral coefficient used, counting the constant one as 0. Default 1: the band
   * starts at the lowest non-constant frequency.
   */
  vtkSetClampMacro(BandStart, int, 1, VTK_INT_MAX);
  vtkGetMacro(BandStart, int);
  ///@}

  ///@{
  /**
   * METHOD_SPECTRAL_WATERMARK (the default) or METHOD_OHBUCHI2002, the paper as written:
   * contiguous chips, one chip sequence for the three axes, plain synthesis, and the band from
   * coefficient 0 (BandStart is then not used). The reference records it, and extraction
   * follows it. Make the patches with the same method.
   */
  vtkSetClampMacro(Method, int, METHOD_SPECTRAL_WATERMARK, METHOD_OHBUCHI2002);
  vtkGetMacro(Method, int);
  ///@}

  ///@{
  /**
   * Choices in which to follow the paper rather than the Method: swm::departureName()s
   * separated by commas, e.g. "chip-interleaving,synthesis-window" (see swm::Departure and the
   * README's table). Empty (the default) for none. The layout's (chip-interleaving, chips-per-axis,
   * synthesis-window, band-skips-constant, checksum, channel-code) are this filter's, and the
   * reference records them (format version 5 when they mix the presets). The benchmark's ablation
   * turns each departure off this way.
   */
  vtkSetStringMacro(PaperChoices);
  vtkGetStringMacro(PaperChoices);
  ///@}

  /// The channel codes of ChannelCode.
  enum ChannelCodes
  {
    CHANNEL_CODE_AUTOMATIC = -1,
    CHANNEL_CODE_REPETITION = 0,
    CHANNEL_CODE_CONVOLUTIONAL = 1
  };

  ///@{
  /**
   * How the payload becomes the bits the chips carry (see swm::ChannelCode):
   * CHANNEL_CODE_REPETITION repeats each payload bit over its chips; CHANNEL_CODE_CONVOLUTIONAL
   * encodes the payload with the rate-1/2, constraint-length-7 convolutional code and repeats
   * its channel bits over the same band, and extraction decodes it by soft-decision Viterbi.
   * Both use payload x ChipRate coefficients; the convolutional code needs about 2.2 chips per
   * payload bit (a chip rate of 3 or more). CHANNEL_CODE_AUTOMATIC, the default, takes the
   * convolutional code when the band holds it and repetition otherwise: on the benchmark's grid
   * the code reads more cells without a bit error, and loses more bits in the cells it fails
   * (see the README's "Channel code"). The reference records the code (format version 4 for the
   * convolutional code). Not used with METHOD_OHBUCHI2002, which repeats.
   */
  vtkSetClampMacro(ChannelCode, int, CHANNEL_CODE_AUTOMATIC, CHANNEL_CODE_CONVOLUTIONAL);
  vtkGetMacro(ChannelCode, int);
  ///@}

protected:
  vtkSpectralWatermarkEmbed();
  ~vtkSpectralWatermarkEmbed() override;

  /**
   * Both outputs keep the input's points and polygons: the watermarked mesh (its points
   * moved) and the reference.
   */
  int GetInputPortKeptByOutput(int outputPort) override;

  /**
   * Embeds Message with Key in every patch (see the class description).
   */
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  ///@{
  /**
   * The parameters; see their Set and Get methods.
   */
  char* Message = nullptr;
  int ChipRate = 0;
  double Strength = 0.001;
  double TargetMRMS = 0.0;
  int BandStart = 1;
  char* PaperChoices = nullptr;
  int Method = METHOD_SPECTRAL_WATERMARK;
  int ChannelCode = CHANNEL_CODE_AUTOMATIC;
  ///@}

private:
  vtkSpectralWatermarkEmbed(const vtkSpectralWatermarkEmbed&) = delete;
  void operator=(const vtkSpectralWatermarkEmbed&) = delete;
};

#endif
