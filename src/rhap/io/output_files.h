#pragma once
// Output files that are complete or absent. Each file is written under a temporary name in the
// folder of its target (".NAME.tmp-PID-N") and renamed onto the target only when every file of
// the set has been written, so a command that fails — by an error, an exception or a bad option
// found late — leaves neither a half-written file nor a part of a set of files behind, and an
// existing target is replaced only by a complete file. Renaming within one folder is atomic.
//
//   io::OutputFiles out;
//   write_csv(out.add("run.csv"));      // the writers get the temporary names
//   write_png(out.add("run.png"));
//   out.commit();                      // both appear; without commit() neither does
#include <string>
#include <utility>
#include <vector>

namespace rhap::io {

class OutputFiles {
 public:
  OutputFiles() = default;
  // Removes the temporaries of a set not committed (on an error or an exception).
  ~OutputFiles();
  OutputFiles(const OutputFiles&) = delete;
  OutputFiles& operator=(const OutputFiles&) = delete;

  // The temporary path to write `target` to. rhap::Error naming the target when it was added
  // before, is a folder, or its folder does not exist.
  std::string add(const std::string& target);
  // add() and write(temporary); an rhap::Error from write names the target, not the temporary.
  template <class Write>
  void write(const std::string& target, Write&& write) {
    const std::string temp = add(target);
    try {
      std::forward<Write>(write)(temp);
    } catch (const std::exception& e) {
      rethrow_naming_target(e, temp, target);
    }
  }
  // Renames every temporary onto its target, in the order added. A temporary that was never
  // written is an error. If a rename fails, the targets renamed so far are removed again and the
  // remaining temporaries too, and rhap::Error names the file: all or none.
  void commit();
  // Removes the temporaries now (what the destructor does for a set not committed).
  void discard();

  std::vector<std::string> targets() const;
  bool committed() const { return committed_; }

 private:
  [[noreturn]] static void rethrow_naming_target(const std::exception& e, const std::string& temp,
                                                 const std::string& target);
  std::vector<std::pair<std::string, std::string>> files_;  // (target, temporary)
  bool committed_ = false;
};

// One file written through OutputFiles: write(temporary), then the rename.
template <class Write>
void write_file_atomically(const std::string& target, Write&& write) {
  OutputFiles out;
  out.write(target, std::forward<Write>(write));
  out.commit();
}

// The temporary name OutputFiles uses for `target` in this process, without the counter: a
// prefix to look for ("DIR/.NAME.tmp-PID-").
std::string temporary_prefix(const std::string& target);

}  // namespace rhap::io
