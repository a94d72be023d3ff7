#pragma once

#include <cstdint>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tools/frames/frame_record.hpp"

namespace talon::frames {

/// The sidecar's first bytes: format name and version, then a newline.
inline constexpr std::string_view kSidecarMagic = "talon-frames 1\n";

/// The sidecar beside a trace: `out/trace.jsonl` keeps its frames in `out/trace.frames.bin`.
std::string SidecarPathFor(const std::string& trace_path);

/// Writes a frames sidecar: the magic line, then JPEGs one after another; the trace's frame
/// records say where each lies. Stops taking blobs once they would pass `max_bytes`, so a long
/// mission's sidecar stays bounded.
class FrameSidecarWriter {
 public:
  /// Throws FramesError when the file cannot be written.
  FrameSidecarWriter(const std::string& path, std::int64_t max_bytes);

  /// Appends one blob; nullopt (and nothing written) once it would pass max_bytes.
  std::optional<BlobRef> Append(const std::vector<unsigned char>& bytes);
  /// True once a blob was refused for the cap.
  bool full() const { return full_; }
  std::int64_t bytes_written() const { return bytes_written_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::ofstream out_;
  std::int64_t max_bytes_ = 0;
  std::int64_t bytes_written_ = 0;
  bool full_ = false;
};

/// Reads blobs back from a sidecar. Every error names the file and what is wrong with it.
class FrameSidecarReader {
 public:
  /// Throws FramesError when the file is missing, unreadable or not a talon-frames sidecar.
  explicit FrameSidecarReader(const std::string& path);

  /// The JPEG at `blob`; throws FramesError when it lies beyond the file's end (a truncated
  /// sidecar) or is not a whole JPEG (a damaged one). `what` names it ("frame at t=12.30 s").
  std::vector<unsigned char> Read(const BlobRef& blob, const std::string& what) const;
  std::int64_t size_bytes() const { return size_bytes_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::string bytes_;
  std::int64_t size_bytes_ = 0;
};

}  // namespace talon::frames
