// What each detector stage picture of `salsa detect` shows (detect_outputs.h
// lists the files): its title with the paper's figure number, a line or two on
// what a value means and the options behind it, and its colour scale.
#pragma once

#include "core/saliency/detector_options.h"
#include "harness/io/stage_figure.h"

namespace salsa::harness {

// channel: 0 H, 1 S, 2 V.
StageCaption HsvCaption(int channel, const saliency::DetectorOptions& options);  // Fig. 3
StageCaption UniformityCaption(bool feature, int channel,
                               const saliency::DetectorOptions& options);  // Fig. 5, 6, 8, 9
StageCaption CombinedUniformityCaption();                                  // Fig. 10
StageCaption EntropyCaption(int channel, const saliency::DetectorOptions& options,
                            int image_width);  // Fig. 12
StageCaption CombinedEntropyCaption();         // Fig. 13
StageCaption SaliencyCaption();                // Fig. 14

}  // namespace salsa::harness
