#pragma once
// The frame renderer behind VideoFrameRenderer::Create (lib/render only): one cairo image surface
// the size of the video, cut into regions by the layout. 2-D regions are drawn by cairo straight
// into their part of the surface; the 3-D region is rendered by OSMesa and copied in with OpenCV.

#include <memory>
#include <string>

#include "zmpkit/render/video.h"

namespace zmpkit::render {

/// nullptr with `error` when the options or the trial cannot make frames.
std::unique_ptr<VideoFrameRenderer> MakeVideoCanvas(const Trial& trial, const ZmpAnalysis& analysis,
                                                    const VideoOptions& options, std::string& error);

}  // namespace zmpkit::render
