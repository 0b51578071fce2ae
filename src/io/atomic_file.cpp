#include "apfstar/io/atomic_file.hpp"

#include <signal.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <system_error>

#include "apfstar/core/error.hpp"

namespace apfstar {
namespace {

// The temporary files being written, so that SIGINT, SIGTERM and SIGHUP remove them before the
// process dies (unlink is async-signal-safe). SIGKILL cannot be caught: a `NAME.tmp.PID` may
// then remain, never a half-written NAME (docs/errors.md, "Nothing lost").
constexpr std::size_t kSlots = 64;
std::array<std::atomic<const char*>, kSlots> g_temps{};

extern "C" void remove_temps_and_die(int sig) {
  for (auto& slot : g_temps) {
    if (const char* p = slot.load()) ::unlink(p);
  }
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

void install_handlers_once() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (const int sig : {SIGINT, SIGTERM, SIGHUP}) {
      struct sigaction old {};
      if (::sigaction(sig, nullptr, &old) != 0 || old.sa_handler != SIG_DFL) continue;  // keep SIG_IGN etc.
      struct sigaction sa {};
      sa.sa_handler = remove_temps_and_die;
      sigemptyset(&sa.sa_mask);
      sa.sa_flags = 0;
      ::sigaction(sig, &sa, nullptr);
    }
  });
}

int register_temp(const char* path) {
  install_handlers_once();
  for (std::size_t i = 0; i < kSlots; ++i) {
    const char* expected = nullptr;
    if (g_temps[i].compare_exchange_strong(expected, path)) return static_cast<int>(i);
  }
  return -1;  // more than kSlots open at once: still removed by the destructor
}

void unregister_temp(int slot) {
  if (slot >= 0) g_temps[static_cast<std::size_t>(slot)].store(nullptr);
}

}  // namespace

AtomicFile::AtomicFile(std::string path)
    : path_(std::move(path)), temp_path_(path_ + ".tmp." + std::to_string(::getpid())) {
  slot_ = register_temp(temp_path_.c_str());
  out_.open(temp_path_, std::ios::binary | std::ios::trunc);
  if (!out_) {
    unregister_temp(slot_);
    throw InputError(path_ + ": cannot create the file (is the folder writable?)");
  }
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    out_.close();
    std::remove(temp_path_.c_str());
  }
  unregister_temp(slot_);
}

void AtomicFile::commit() {
  out_.flush();
  const bool ok = static_cast<bool>(out_);
  out_.close();
  if (!ok || out_.fail()) throw InputError(path_ + ": writing failed (disk full?)");
  if (std::rename(temp_path_.c_str(), path_.c_str()) != 0) {
    throw InputError(path_ + ": cannot move the finished file into place");
  }
  committed_ = true;
  unregister_temp(slot_);
  slot_ = -1;
}

void write_file_atomically(const std::string& path, const std::string& text) {
  AtomicFile f(path);
  f.stream() << text;
  f.commit();
}

void ensure_directory(const std::string& path) {
  if (path.empty()) return;
  std::error_code ec;
  if (std::filesystem::is_symlink(std::filesystem::symlink_status(path, ec)) &&
      !std::filesystem::exists(std::filesystem::status(path, ec))) {
    throw InputError(path + ": is a symbolic link to '" + std::filesystem::read_symlink(path, ec).string() +
                     "', which does not exist (a dangling link); remove it or give another output folder");
  }
  std::filesystem::create_directories(path, ec);
  if (ec || !std::filesystem::is_directory(path)) {
    throw InputError(path + ": cannot create the output folder (" + ec.message() + ")");
  }
}

}  // namespace apfstar
