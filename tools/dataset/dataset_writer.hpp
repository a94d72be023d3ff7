#pragma once

#include <iosfwd>
#include <string>

#include "tools/dataset/dataset_params.hpp"

namespace talon::tools {

/// What WriteDataset did.
struct DatasetWriteStats {
  int rendered = 0;  ///< images drawn and written this run
  int skipped = 0;   ///< images already on disk (a resumed run)
  int negatives = 0;
  int boxes = 0;
  double render_s = 0.0;  ///< wall time spent drawing, rendering and writing images
};

/// Writes a data set into out_dir (made if missing):
///   images/NNNNNN.png   the rendered images
///   labels/NNNNNN.txt   YOLO labels, one line "0 cx cy w h" per balloon, normalised to the
///                       image (cx = (x_px + 0.5) / width, as boxes are in pixel-edge
///                       coordinates); empty for a negative image
///   annotations.json    COCO detection JSON (one category "balloon"; each annotation also
///                       names the balloon's colour, range and diameter)
///   manifest.json       the format, the generation parameters with their seed, the command
/// An image whose label file exists is skipped (its label rebuilt from the seed without
/// rendering), so an interrupted run resumes; a label file is written after its image, by
/// rename, so one that exists is whole. Throws std::invalid_argument when out_dir holds a data
/// set made with other parameters, std::runtime_error when a file cannot be written.
/// A progress line per image goes to `progress` ("[i/n] ... images/s").
DatasetWriteStats WriteDataset(const DatasetParams& params, const std::string& out_dir,
                               const std::string& command_line, std::ostream& progress);

}  // namespace talon::tools
