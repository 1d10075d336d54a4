#include "image_writer.h"

#include <cstring>
#include <filesystem>

#include "image_io.h"

namespace stereovp::golden {

namespace {
ImageWriter* g_installed = nullptr;

bool same_pixels(const cv::Mat& a, const cv::Mat& b) {
  if (a.size != b.size || a.type() != b.type()) return false;
  const size_t row = a.cols * a.elemSize();
  for (int y = 0; y < a.rows; ++y)
    if (std::memcmp(a.ptr(y), b.ptr(y), row) != 0) return false;
  return true;
}
}  // namespace

ImageWriter::ImageWriter(std::size_t capacity) : capacity_(capacity < 1 ? 1 : capacity) {
  worker_ = std::thread([this] { run(); });
}

ImageWriter::~ImageWriter() {
  {
    std::lock_guard<std::mutex> lock(m_);
    stop_ = true;
  }
  changed_.notify_all();
  worker_.join();
}

void ImageWriter::rethrow_error_locked() {
  if (error_) std::rethrow_exception(error_);
}

void ImageWriter::submit(const std::string& path, cv::Mat image) {
  {
    std::lock_guard<std::mutex> lock(m_);
    rethrow_error_locked();
  }
  check_image_writable(path);
  std::unique_lock<std::mutex> lock(m_);
  changed_.wait(lock, [this] { return queue_.size() < capacity_ || error_; });
  rethrow_error_locked();
  queue_.emplace_back(path, std::move(image));
  lock.unlock();
  changed_.notify_all();
}

void ImageWriter::flush() {
  std::unique_lock<std::mutex> lock(m_);
  changed_.wait(lock, [this] { return queue_.empty() && !busy_; });
  rethrow_error_locked();
}

void ImageWriter::run() {
  std::unique_lock<std::mutex> lock(m_);
  for (;;) {
    changed_.wait(lock, [this] { return !queue_.empty() || stop_; });
    if (queue_.empty()) return;  // stop_, and everything written
    std::pair<std::string, cv::Mat> item = std::move(queue_.front());
    queue_.pop_front();
    busy_ = true;
    lock.unlock();
    changed_.notify_all();  // room in the queue
    std::exception_ptr e;
    bool encoded = false;
    try {
      const std::string ext = std::filesystem::path(item.first).extension().string();
      if (item.second.empty()) {
        // Refused by the encoder: through write_image's own path, for its exact message.
        write_image_unchecked(item.first, item.second);
      } else if (ext != last_ext_ || !same_pixels(item.second, last_image_)) {
        last_image_.release();  // until the new bytes are there
        last_bytes_ = encode_image(item.first, item.second);
        last_ext_ = ext;
        last_image_ = item.second;
        encoded = true;
      }
      if (!item.second.empty()) write_encoded_unchecked(item.first, last_bytes_);
    } catch (...) {
      e = std::current_exception();
    }
    item.second.release();
    lock.lock();
    busy_ = false;
    if (!e) ++written_, encoded_ += encoded;
    if (e && !error_) {
      error_ = e;
      queue_.clear();  // nothing is written after a failed image, as when the writes stop at the error
    }
    changed_.notify_all();
  }
}

std::size_t ImageWriter::written() {
  std::lock_guard<std::mutex> lock(m_);
  return written_;
}

std::size_t ImageWriter::encoded() {
  std::lock_guard<std::mutex> lock(m_);
  return encoded_;
}

ScopedImageWriter::ScopedImageWriter(ImageWriter& w) : previous_(g_installed) { g_installed = &w; }

ScopedImageWriter::~ScopedImageWriter() { g_installed = previous_; }

void write_image_deferred(const std::string& path, cv::Mat image) {
  if (g_installed)
    g_installed->submit(path, std::move(image));
  else
    write_image(path, image);
}

}  // namespace stereovp::golden
