// --turntable N and --views N: a sequence of frames of one prepared scene, the mesh loaded and
// prepared once, each frame's camera placed as `facet render --azimuth A --elevation E` places
// it (so frame k of a turntable is that render's image, byte for byte), written as numbered
// files (-o frames/frame_%03d.png) or one animation (-o turntable.gif, -o turntable.webp), with
// the views' cameras.json and their surface buffers.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "buffer_files.hpp"
#include "render_flags.hpp"

namespace facet::cli {

struct SequenceFlags {
    int turntable = 0;           // frames about the up axis
    int views = 0;               // views spread over the sphere
    std::string viewsElevation;  // "MIN,MAX" degrees
    double fps = 12.0;           // an animation's
    float webpQuality = 90.0f;   // an animated WebP's
    bool webpLossless = false;
    bool asked() const { return turntable > 0 || views > 0; }
};

void addSequenceFlags(CLI::App& app, SequenceFlags& flags);

// What a sequence's -o names: numbered images, or one animation.
enum class Animation { none, gif, webp };
Animation animationOf(const std::string& output);

// Refuses what a sequence cannot be, before any file is read: both flags, an output that is
// neither a numbered pattern nor .gif or .webp, buffers not numbered, an animation of views,
// WebP's flags without a .webp.
void checkSequence(const SequenceFlags& flags, const std::string& output,
                   const BufferOutputs& buffers, const RenderOptions& options);

// The files the sequence writes (its frames, buffers and cameras.json), in order.
std::vector<std::string> sequenceFiles(const SequenceFlags& flags, const std::string& output,
                                       const BufferOutputs& buffers);

// Renders and writes every frame; returns how many.
int renderSequence(const SequenceFlags& flags, const std::string& output,
                   const BufferOutputs& buffers, const RenderFlags& renderFlags,
                   PreparedRender& prepared, Renderer& renderer, int pngLevel);

}  // namespace facet::cli
