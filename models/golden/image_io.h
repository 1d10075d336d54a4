#pragma once
// Image files in and out through OpenCV, with the error handling the CLI promises: a missing,
// unreadable or corrupt input is an InputError naming the file; outputs are written to a
// temporary name and put in place (output_files.h), so a failed write leaves no partial file.
#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace stereovp::golden {

// 8-bit BGR/gray as OpenCV decodes it (IMREAD_COLOR for colour sources, unchanged for gray).
cv::Mat read_image(const std::string& path, const std::string& role);

// Single-channel image of any depth exactly as stored (ground truth, masks). PFM gives CV_32F.
cv::Mat read_raw_image(const std::string& path, const std::string& role);

void write_image(const std::string& path, const cv::Mat& image);

// write_image without its check_image_writable (done already, e.g. on another thread): the
// temporary file, the encoder and the rename, with the same errors.
void write_image_unchecked(const std::string& path, const cv::Mat& image);

// The bytes write_image would put in the file (the encoder of path's extension), in memory.
std::vector<uint8_t> encode_image(const std::string& path, const cv::Mat& image);
// Bytes from encode_image written as write_image_unchecked writes (temporary name + rename).
void write_encoded_unchecked(const std::string& path, const std::vector<uint8_t>& bytes);

// Checks up front that a file can be created at path (so no work is done before a
// predictable failure); does not leave the file behind.
void check_writable(const std::string& path);

// check_writable, and OpenCV has an encoder for the file's extension.
void check_image_writable(const std::string& path);

}  // namespace stereovp::golden
