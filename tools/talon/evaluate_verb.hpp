#pragma once

#include <CLI/CLI.hpp>

namespace talon::tools {

/// Adds `talon evaluate --data DIR [--detector colour|dnn:MODEL.onnx] [--iou 0.5]
/// [--score S] [--json]`: a detector's precision, recall and mAP on a `talon dataset` folder,
/// recall per balloon colour, and its time per frame (tools/dataset/README.md). Exit 0, or 2
/// on bad input.
void AddEvaluateVerb(CLI::App& app);

}  // namespace talon::tools
