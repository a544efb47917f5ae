#pragma once
// OutputFolder: the files one command writes into a folder, published together as one set.
//
// open() locks the folder against every other VertiSim++ process (an flock on `.vertisim.lock`,
// which the kernel releases however the process ends; the file is removed again when the
// command ends), finishes or drops what a killed process
// left behind and creates an empty staging folder inside it. The command writes its files into
// staging(); commit() publishes them:
//   1. it writes a journal (`.vertisim-commit.json`) naming every staged file and every file of
//      the folder's previous set that this set replaces;
//   2. renames the staged files into the folder and removes the replaced ones;
//   3. writes the set's record (`run-info.json`, `plan-info.json`: the files, and the facts that
//      differ between identical runs, such as wall times and absolute paths);
//   4. removes the journal and the staging folder.
// A process killed before the journal is complete leaves the previous set whole (the next open()
// drops its staging folder); killed after, the next open() finishes its commit from the journal.
// Without commit(), the destructor drops the staging folder, and a folder that open() created
// is removed again: a failed command changes nothing in the folder.
// docs/architecture.md §6.2 describes the layout.

#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace vertisim::app {

class OutputFolder {
 public:
  // A fact of the record: its key and its value as JSON text (sdk::json_string, json_number).
  using Field = std::pair<std::string, std::string>;
  // Called between the steps of commit() with the step's name ("journal", "renamed <file>",
  // "record"): lets a test end the process at each point of the commit.
  using CommitObserver = std::function<void(const std::string& step)>;

  static constexpr const char* kLockFile = ".vertisim.lock";
  static constexpr const char* kJournalFile = ".vertisim-commit.json";

  // `record` is the file name of the set's record, e.g. "run-info.json"; `command` goes into it.
  OutputFolder(std::filesystem::path folder, std::string record, std::string command);
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;
  ~OutputFolder();

  // Creates the folder (and missing parents), takes the lock, recovers from a killed commit,
  // removes stale staging folders and `*.tmp-*` temporaries, and creates the staging folder.
  // Throws std::runtime_error naming the folder: not creatable, not writable, or locked by
  // another process (with its process id).
  void open();

  const std::filesystem::path& folder() const { return folder_; }
  const std::filesystem::path& staging() const { return staging_; }

  // A file of the folder that the new set replaces even when no earlier record lists it (a
  // plan that failed replaces `plan.json`, whoever wrote it).
  void replaces(std::string file_name);

  // Publishes every file in staging() as the folder's set, with `fields` in the record. Returns
  // the names of the published files, sorted. Throws std::runtime_error when a step fails; the
  // journal then lets the next open() finish the commit.
  std::vector<std::string> commit(const std::vector<Field>& fields);

  // Drops the staging folder (and the folder itself when open() created it and it is empty
  // apart from the lock); the previous set stays. Called by the destructor without commit().
  void discard() noexcept;

  void set_commit_observer(CommitObserver observer) { observer_ = std::move(observer); }

  // The files the folder's record lists, or empty when there is no record.
  static std::vector<std::string> recorded_files(const std::filesystem::path& record);

 private:
  void lock();
  void release() noexcept;
  void recover();
  void remove_stale();
  void step(const std::string& name);

  std::filesystem::path folder_;
  std::string record_;
  std::string command_;
  std::filesystem::path staging_;
  std::vector<std::filesystem::path> created_;  // folders open() made, deepest first
  std::vector<std::string> replaced_;
  int lock_fd_ = -1;
  bool committed_ = false;
  CommitObserver observer_;
};

}  // namespace vertisim::app
