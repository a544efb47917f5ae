#include "app/output_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "config/yaml_tree.hpp"
#include "vertisim/sdk/atomic_file.hpp"
#include "vertisim/sdk/json_text.hpp"

namespace vertisim::app {
namespace {

namespace fs = std::filesystem;

constexpr const char* kStagingPrefix = ".staging-";

std::string quoted(const fs::path& p) {
  return "'" + p.string() + "'";
}

// A temporary sdk::AtomicFile leaves when its process is killed: `<name>.tmp-<digits>`. (A staged
// database's `-journal` and `-wal` files are inside the staging folder and go with it.)
bool is_temporary(const std::string& name) {
  const std::size_t at = name.rfind(".tmp-");
  if (at == std::string::npos || at + 5 == name.size()) return false;
  return std::all_of(name.begin() + static_cast<std::ptrdiff_t>(at) + 5, name.end(),
                     [](char c) { return c >= '0' && c <= '9'; });
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> string_list(const sdk::ParamNode& root, std::string_view key) {
  std::vector<std::string> out;
  const sdk::ParamNode* list = root.find(key);
  if (list == nullptr || list->type != sdk::ParamNode::Type::sequence) return out;
  for (const auto& item : list->items)
    if (item.type == sdk::ParamNode::Type::scalar) out.push_back(item.scalar);
  return out;
}

std::string json_list(const std::vector<std::string>& items, const char* indent) {
  if (items.empty()) return "[]";
  std::string out = "[";
  for (std::size_t i = 0; i < items.size(); ++i) {
    out += i ? ",\n" : "\n";
    out += indent;
    sdk::append_json_string(out, items[i]);
  }
  return out + "\n" + std::string(indent).substr(2) + "]";
}

// A file name the journal may name: no folder part, not `.` or `..` (a damaged journal must not
// send renames elsewhere).
bool plain_name(const std::string& name) {
  return !name.empty() && name != "." && name != ".." && name.find('/') == std::string::npos;
}

void sync_folder(const fs::path& folder) {
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

// Renames the staged entry over the folder's entry of the same name (a folder replaces a folder).
void move_into_place(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  if (fs::is_directory(to, ec) && !fs::is_symlink(to, ec)) fs::remove_all(to, ec);
  fs::rename(from, to, ec);
  if (ec) throw std::runtime_error("cannot publish " + quoted(to) + ": " + ec.message());
}

// Carries out a journal: every step can be repeated, so a commit killed halfway is finished by
// running the same journal again.
void apply_journal(const fs::path& folder, const sdk::ParamNode& journal,
                   const std::function<void(const std::string&)>& step) {
  const sdk::ParamNode* staging_name = journal.find("staging");
  if (staging_name == nullptr || staging_name->type != sdk::ParamNode::Type::scalar ||
      !plain_name(staging_name->scalar) || staging_name->scalar.rfind(kStagingPrefix, 0) != 0)
    throw std::runtime_error("the commit journal in " + quoted(folder) +
                             " names no staging folder");
  const fs::path staging = folder / staging_name->scalar;
  std::error_code ec;
  for (const std::string& name : string_list(journal, "remove")) {
    if (!plain_name(name)) continue;
    fs::remove_all(folder / name, ec);
    if (ec)
      throw std::runtime_error("cannot remove " + quoted(folder / name) + ": " + ec.message());
  }
  for (const std::string& name : string_list(journal, "publish")) {
    if (!plain_name(name)) continue;
    if (!fs::exists(fs::symlink_status(staging / name, ec))) continue;  // renamed already
    move_into_place(staging / name, folder / name);
    if (step) step("renamed " + name);
  }
  sync_folder(folder);
  fs::remove(folder / OutputFolder::kJournalFile, ec);
  fs::remove_all(staging, ec);
}

}  // namespace

OutputFolder::OutputFolder(fs::path folder, std::string record, std::string command)
    : folder_(std::move(folder)), record_(std::move(record)), command_(std::move(command)) {}

OutputFolder::~OutputFolder() {
  if (!committed_) discard();
  release();
}

void OutputFolder::release() noexcept {
  if (lock_fd_ < 0) return;
  // Unlinked while still held: a process that opened this file meanwhile finds it gone after
  // its flock and tries again on a new one (lock()).
  ::unlink((folder_ / kLockFile).c_str());
  ::close(lock_fd_);
  lock_fd_ = -1;
}

void OutputFolder::open() {
  std::error_code ec;
  for (fs::path p = folder_.lexically_normal(); !p.empty() && !fs::exists(p, ec);
       p = p.parent_path()) {
    created_.push_back(p);
    if (p == p.parent_path()) break;
  }
  fs::create_directories(folder_, ec);
  if (ec || !fs::is_directory(folder_)) {
    discard();
    throw std::runtime_error("cannot create output folder " + quoted(folder_) + ": " +
                             (ec ? ec.message() : std::string("not a folder")));
  }
  lock();
  recover();
  remove_stale();
  staging_ = folder_ / (kStagingPrefix + std::to_string(::getpid()));
  fs::create_directory(staging_, ec);
  if (ec) {
    discard();
    throw std::runtime_error("cannot create the staging folder " + quoted(staging_) + ": " +
                             ec.message());
  }
}

void OutputFolder::lock() {
  const fs::path file = folder_ / kLockFile;
  int error = 0;
  for (int attempt = 0;; ++attempt) {
    lock_fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (lock_fd_ < 0) {
      const std::string why = std::strerror(errno);
      discard();
      throw std::runtime_error("cannot write into output folder " + quoted(folder_) + ": " + why);
    }
    if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
      error = errno;  // EWOULDBLOCK: another process holds it
      break;
    }
    // Ours only if the file is still the folder's lock file: its holder unlinks it on release.
    struct stat held {
    }, named{};
    if (::fstat(lock_fd_, &held) == 0 && ::stat(file.c_str(), &named) == 0 &&
        held.st_dev == named.st_dev && held.st_ino == named.st_ino) {
      // Who holds the lock, for the message of a process that finds it taken.
      const std::string pid = std::to_string(::getpid()) + "\n";
      if (::ftruncate(lock_fd_, 0) == 0) {
        [[maybe_unused]] const ssize_t n = ::pwrite(lock_fd_, pid.data(), pid.size(), 0);
      }
      return;
    }
    ::close(lock_fd_);
    lock_fd_ = -1;
    if (attempt == 100) {
      discard();
      throw std::runtime_error("cannot lock output folder " + quoted(folder_) +
                               ": its lock file keeps changing");
    }
  }
  {
    char holder[32] = {};
    const ssize_t n = ::pread(lock_fd_, holder, sizeof holder - 1, 0);
    std::string pid = n > 0 ? std::string(holder, static_cast<std::size_t>(n)) : "";
    pid.erase(std::remove(pid.begin(), pid.end(), '\n'), pid.end());
    ::close(lock_fd_);
    lock_fd_ = -1;
    created_.clear();  // the folder is the other process's now
    if (error == EWOULDBLOCK)
      throw std::runtime_error("output folder " + quoted(folder_) +
                               " is being written by another vertisim process" +
                               (pid.empty() ? "" : " (pid " + pid + ")") +
                               "; wait for it to end or write into another folder");
    throw std::runtime_error("cannot lock output folder " + quoted(folder_) + ": " +
                             std::strerror(error));
  }
}

void OutputFolder::recover() {
  const fs::path journal = folder_ / kJournalFile;
  std::error_code ec;
  if (!fs::exists(journal, ec)) return;
  sdk::ParamNode tree;
  try {
    tree = config::parse_yaml(read_text(journal), journal.string());
  } catch (const std::exception&) {
    // Only a complete journal is renamed into place, so this one was damaged afterwards; its
    // staging folder is dropped below like any other.
    fs::remove(journal, ec);
    return;
  }
  apply_journal(folder_, tree, {});
}

void OutputFolder::remove_stale() {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(folder_, ec)) {
    const std::string name = entry.path().filename().string();
    std::error_code remove_ec;
    if (name.rfind(kStagingPrefix, 0) == 0)
      fs::remove_all(entry.path(), remove_ec);  // no other process writes here: we hold the lock
    else if (is_temporary(name) || name == std::string(kJournalFile) + ".tmp")
      fs::remove(entry.path(), remove_ec);
  }
}

void OutputFolder::replaces(std::string file_name) {
  replaced_.push_back(std::move(file_name));
}

void OutputFolder::step(const std::string& name) {
  if (observer_) observer_(name);
}

std::vector<std::string> OutputFolder::recorded_files(const fs::path& record) {
  std::error_code ec;
  if (!fs::is_regular_file(record, ec)) return {};
  try {
    return string_list(config::parse_yaml(read_text(record), record.string()), "files");
  } catch (const std::exception&) {
    return {};  // an unreadable record lists nothing; its files are replaced by name only
  }
}

std::vector<std::string> OutputFolder::commit(const std::vector<Field>& fields) {
  if (staging_.empty()) throw std::logic_error("OutputFolder::commit before open");
  if (committed_) throw std::logic_error("OutputFolder::commit called twice");
  std::error_code ec;
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(staging_, ec)) {
    const std::string name = entry.path().filename().string();
    if (name == record_ || name == kLockFile || name == kJournalFile) continue;
    files.push_back(name);
  }
  if (ec) throw std::runtime_error("cannot list " + quoted(staging_) + ": " + ec.message());
  std::sort(files.begin(), files.end());

  // What the previous set had and this one does not.
  std::vector<std::string> remove = {record_};
  std::vector<std::string> previous = recorded_files(folder_ / record_);
  previous.insert(previous.end(), replaced_.begin(), replaced_.end());
  for (const std::string& name : previous)
    if (plain_name(name) && !std::binary_search(files.begin(), files.end(), name) &&
        std::find(remove.begin(), remove.end(), name) == remove.end())
      remove.push_back(name);

  {
    std::string text = "{\n  \"command\": " + sdk::json_string(command_) +
                       ",\n  \"files\": " + json_list(files, "    ");
    for (const auto& [key, value] : fields) text += ",\n  " + sdk::json_string(key) + ": " + value;
    text += "\n}\n";
    sdk::AtomicFile record(staging_ / record_);
    record.stream() << text;
    record.commit();
  }
  std::vector<std::string> publish = files;
  publish.push_back(record_);  // last: a folder with a record has its whole set

  {
    std::string text = "{\n  \"staging\": " + sdk::json_string(staging_.filename().string()) +
                       ",\n  \"remove\": " + json_list(remove, "    ") +
                       ",\n  \"publish\": " + json_list(publish, "    ") + "\n}\n";
    const fs::path temporary = folder_ / (std::string(kJournalFile) + ".tmp");
    {
      std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
      out << text;
      out.flush();
      if (!out) {
        fs::remove(temporary, ec);
        throw std::runtime_error("cannot write the commit journal in " + quoted(folder_));
      }
    }
    if (const int fd = ::open(temporary.c_str(), O_RDONLY | O_CLOEXEC); fd >= 0) {
      ::fsync(fd);
      ::close(fd);
    }
    fs::rename(temporary, folder_ / kJournalFile, ec);
    if (ec) {
      fs::remove(temporary, ec);
      throw std::runtime_error("cannot write the commit journal in " + quoted(folder_) + ": " +
                               ec.message());
    }
    sync_folder(folder_);
  }
  committed_ = true;  // from here on the journal, not discard(), decides the folder's state
  step("journal");
  // Carried out from the file, as recover() would: one path for a commit and its recovery.
  apply_journal(folder_, config::parse_yaml(read_text(folder_ / kJournalFile), kJournalFile),
                [this](const std::string& s) { step(s); });
  return files;
}

void OutputFolder::discard() noexcept {
  std::error_code ec;
  if (!staging_.empty()) fs::remove_all(staging_, ec);
  staging_.clear();
  release();
  for (const fs::path& p : created_) {
    if (!fs::is_empty(p, ec) || ec) break;
    fs::remove(p, ec);
  }
  created_.clear();
}

}  // namespace vertisim::app
