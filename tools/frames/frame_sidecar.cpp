#include "tools/frames/frame_sidecar.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iterator>

#include "tools/frames/frames_error.hpp"

namespace talon::frames {

std::string SidecarPathFor(const std::string& trace_path) {
  std::filesystem::path path(trace_path);
  path.replace_extension(".frames.bin");
  return path.string();
}

FrameSidecarWriter::FrameSidecarWriter(const std::string& path, std::int64_t max_bytes)
    : path_(path), out_(path, std::ios::binary | std::ios::trunc), max_bytes_(max_bytes) {
  if (!out_) {
    throw FramesError("cannot write the frames to '" + path + "' (" + std::strerror(errno) + ")");
  }
  out_.write(kSidecarMagic.data(), static_cast<std::streamsize>(kSidecarMagic.size()));
  bytes_written_ = static_cast<std::int64_t>(kSidecarMagic.size());
}

std::optional<BlobRef> FrameSidecarWriter::Append(const std::vector<unsigned char>& bytes) {
  const auto size = static_cast<std::int64_t>(bytes.size());
  if (full_ || bytes_written_ + size > max_bytes_) {
    full_ = true;
    return std::nullopt;
  }
  const BlobRef blob{bytes_written_, size};
  out_.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(size));
  // Flushed per blob: a mission that stops early still leaves every frame its trace names.
  out_.flush();
  if (!out_) throw FramesError("cannot write the frames to '" + path_ + "' (disk full?)");
  bytes_written_ += size;
  return blob;
}

FrameSidecarReader::FrameSidecarReader(const std::string& path) : path_(path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw FramesError("cannot read the frames file '" + path + "' that the trace names (" +
                      std::strerror(errno) + "); it is written beside the trace by talon run");
  }
  bytes_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  size_bytes_ = static_cast<std::int64_t>(bytes_.size());
  if (!std::string_view(bytes_).starts_with(kSidecarMagic)) {
    throw FramesError("'" + path + "' is not a talon-frames sidecar (it does not start with \"" +
                      std::string(kSidecarMagic.substr(0, kSidecarMagic.size() - 1)) + "\")");
  }
}

std::vector<unsigned char> FrameSidecarReader::Read(const BlobRef& blob,
                                                    const std::string& what) const {
  // Compared without adding, so no reference can overflow.
  if (blob.offset < 0 || blob.bytes <= 0 || blob.offset > size_bytes_ ||
      blob.bytes > size_bytes_ - blob.offset) {
    throw FramesError("'" + path_ + "': the " + what + " lies at bytes " +
                      std::to_string(blob.offset) + ".." +
                      std::to_string(blob.offset + blob.bytes) + ", beyond the file's end (" +
                      std::to_string(size_bytes_) + " bytes): the sidecar is truncated");
  }
  const auto* first = reinterpret_cast<const unsigned char*>(bytes_.data()) + blob.offset;
  const unsigned char* last = first + blob.bytes;
  // A JPEG starts with SOI (FF D8) and ends with EOI (FF D9).
  if (blob.bytes < 4 || first[0] != 0xff || first[1] != 0xd8 || last[-2] != 0xff ||
      last[-1] != 0xd9) {
    throw FramesError("'" + path_ + "': the " + what + " at byte " + std::to_string(blob.offset) +
                      " is not a whole JPEG: the sidecar is damaged");
  }
  return {first, last};
}

}  // namespace talon::frames
