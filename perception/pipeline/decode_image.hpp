#pragma once

#include <cstdint>
#include <opencv2/core/mat.hpp>
#include <span>
#include <string>

namespace talon::perception {

/// Decodes the bytes of an image file (any format OpenCV reads: PNG, JPEG, BMP, ...) into an
/// 8-bit BGR image, as `talon detect` reads its files; `name` is for messages. Throws
/// std::invalid_argument naming it when the bytes are empty, are no format OpenCV decodes, or
/// declare a size OpenCV refuses (wider or taller than 2^20 pixels, or more pixels in all than
/// OPENCV_IO_MAX_IMAGE_PIXELS, 2^30 unless set).
cv::Mat DecodeImage(std::span<const std::uint8_t> bytes, const std::string& name);

}  // namespace talon::perception
