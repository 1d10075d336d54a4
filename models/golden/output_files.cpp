#include "output_files.h"

#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <mutex>
#include <stdexcept>

#include "errors.h"

namespace stereovp {

namespace fs = std::filesystem;

namespace {
std::mutex g_mutex;  // guards g_open and its staged_ (put_in_place runs on the PNG writer's thread too)
OutputSet* g_open = nullptr;

fs::path folder_of(const fs::path& p) { return p.has_parent_path() ? p.parent_path() : fs::path("."); }

void rename_or_throw(const fs::path& tmp, const fs::path& path) {
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (!ec) return;
  fs::remove(tmp, ec);
  throw InputError("cannot write '" + path.string() + "': " + ec.message());
}
}  // namespace

fs::path temporary_name(const fs::path& path) {
  return folder_of(path) /
         ("." + path.stem().string() + ".partial-" + std::to_string(::getpid()) + path.extension().string());
}

void put_in_place(const fs::path& tmp, const fs::path& path) {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (g_open)
    g_open->record(tmp, path);
  else
    rename_or_throw(tmp, path);
}

void write_text_file(const fs::path& path, const std::string& text) {
  const fs::path tmp = temporary_name(path);
  {
    std::ofstream f(tmp, std::ios::binary);
    f << text;
    f.close();
    if (!f) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw InputError("cannot write '" + path.string() + "'");
    }
  }
  put_in_place(tmp, path);
}

OutputFile::OutputFile(fs::path path) : path_(std::move(path)) {
  if (!path_.empty()) temp_ = temporary_name(path_).string();
}

OutputFile::~OutputFile() {
  std::error_code ec;
  if (!temp_.empty()) fs::remove(temp_, ec);
}

void OutputFile::done() {
  if (temp_.empty()) return;
  const std::string tmp = std::move(temp_);
  temp_.clear();
  put_in_place(tmp, path_);
}

OutputSet::OutputSet(const fs::path& dir, Ownership ownership) : dir_(dir), ownership_(ownership) {
  std::error_code ec;
  if (!dir.empty()) {
    fs::path p = fs::absolute(dir, ec).lexically_normal();
    if (p.filename().empty()) p = p.parent_path();  // "out/"
    for (; p.has_relative_path() && !fs::exists(p, ec); p = p.parent_path()) created_.push_back(p);
    fs::create_directories(dir, ec);
    if (!fs::is_directory(dir, ec)) {
      roll_back();
      throw InputError("cannot create output directory '" + dir.string() + "'");
    }
  }
  std::lock_guard<std::mutex> lock(g_mutex);
  if (g_open) {
    roll_back();
    throw std::logic_error("OutputSet: one command's outputs at a time");
  }
  g_open = this;
}

OutputSet::~OutputSet() {
  if (closed_) return;
  {
    std::lock_guard<std::mutex> lock(g_mutex);
    g_open = nullptr;
  }
  roll_back();
}

void OutputSet::record(const fs::path& tmp, const fs::path& path) {
  // A file written twice (the same temporary name) is renamed once, at its first place in the order.
  const auto same = [&](const auto& s) { return s.second == path; };
  const auto it = std::find_if(staged_.begin(), staged_.end(), same);
  if (it == staged_.end()) {
    staged_.emplace_back(tmp, path);
  } else if (it->first != tmp) {
    std::error_code ec;
    fs::remove(it->first, ec);
    it->first = tmp;
  }
}

void OutputSet::commit() {
  std::vector<std::pair<fs::path, fs::path>> staged;
  {
    std::lock_guard<std::mutex> lock(g_mutex);
    g_open = nullptr;
    staged.swap(staged_);
  }
  closed_ = true;
  for (size_t i = 0; i < staged.size(); ++i) {
    try {
      rename_or_throw(staged[i].first, staged[i].second);
    } catch (...) {
      std::error_code ec;
      for (size_t k = 0; k < i; ++k) fs::remove(staged[k].second, ec);
      for (size_t k = i + 1; k < staged.size(); ++k) fs::remove(staged[k].first, ec);
      closed_ = false;  // the destructor removes the folders created
      throw;
    }
  }
  created_.clear();
}

void OutputSet::roll_back() {
  std::error_code ec;
  for (const auto& [tmp, path] : staged_) fs::remove(tmp, ec);
  staged_.clear();
  if (ownership_ == kFolderIsOwned && !dir_.empty() && fs::is_directory(dir_, ec)) {
    std::vector<fs::path> entries;
    for (const auto& e : fs::directory_iterator(dir_, ec)) entries.push_back(e.path());
    for (const auto& e : entries) fs::remove_all(e, ec);
  }
  for (const auto& p : created_)
    if (fs::is_empty(p, ec)) fs::remove(p, ec);
  created_.clear();
}

}  // namespace stereovp
