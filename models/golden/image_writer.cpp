#include "image_writer.h"

#include "image_io.h"

namespace stereovp::golden {

namespace {
ImageWriter* g_installed = nullptr;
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
    try {
      write_image_unchecked(item.first, item.second);
    } catch (...) {
      e = std::current_exception();
    }
    item.second.release();
    lock.lock();
    busy_ = false;
    if (e && !error_) {
      error_ = e;
      queue_.clear();  // nothing is written after a failed image, as when the writes stop at the error
    }
    changed_.notify_all();
  }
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
