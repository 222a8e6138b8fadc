// wavetank::io: the output rules, the lock, partial directories and the
// commit (io/output_dir.hpp), in-process on a scratch directory.
#include "io/output_dir.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

namespace fs = std::filesystem;

namespace wavetank::io {
namespace {

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}
void put(const fs::path& p, const std::string& s) {
  if (p.has_parent_path()) fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << s;
}
nlohmann::json meta_of(const fs::path& d) { return nlohmann::json::parse(slurp(d / "meta.json")); }

// A scratch directory per test, which is also the cwd's sibling: the cwd is
// scratch/cwd, HOME scratch/home.
class IoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    root_ = fs::temp_directory_path() / ("wt_io_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(root_);
    fs::create_directories(root_ / "cwd");
    fs::create_directories(root_ / "home");
    old_cwd_ = fs::current_path();
    fs::current_path(root_ / "cwd");
    const char* h = std::getenv("HOME");
    old_home_ = h ? h : "";
    had_home_ = h != nullptr;
    ::setenv("HOME", (root_ / "home").c_str(), 1);
  }
  void TearDown() override {
    fs::current_path(old_cwd_);
    if (had_home_) ::setenv("HOME", old_home_.c_str(), 1);
    else ::unsetenv("HOME");
    fs::remove_all(root_);
  }
  // A committed result at dir holding `files` (relative) plus meta.json.
  void make_result(const fs::path& dir, const std::vector<std::string>& files, bool force = false) {
    OutputDir out(dir.string(), force);
    for (const auto& f : files) put(out.path(f), "data " + f);
    put(out.path("meta.json"), R"({"kind": "test"})");
    out.commit();
  }
  fs::path root_, old_cwd_;
  std::string old_home_;
  bool had_home_ = false;
};

TEST_F(IoTest, RefusesRootHomeCwdAndTheirRelatives) {
  for (const std::string p : {"", ".", "..", "./", "/", "//", "x/..", "x/.", "../cwd", "../../"})
    EXPECT_THROW(check_output_dir(p, true), OutputRefused) << "'" << p << "'";
  EXPECT_THROW(check_output_dir((root_ / "home").string(), true), OutputRefused);
  EXPECT_THROW(check_output_dir((root_ / "home").string() + "/", true), OutputRefused);
  EXPECT_THROW(check_output_dir(root_.string(), true), OutputRefused);  // contains home and cwd
  EXPECT_THROW(check_output_dir(fs::current_path().string(), true), OutputRefused);
  fs::create_symlink(root_, root_ / "home" / "up");  // a symlink to an ancestor of the cwd
  EXPECT_THROW(check_output_dir((root_ / "home" / "up").string(), true), OutputRefused);
  EXPECT_EQ(check_output_dir("new_result", false), Existing::none);
  EXPECT_EQ(check_output_dir("deeper/new_result/", false), Existing::none);
}

TEST_F(IoTest, MessageNamesThePathAndTheRule) {
  try {
    check_output_dir("..", true);
    FAIL() << "not refused";
  } catch (const OutputRefused& e) {
    EXPECT_NE(std::string(e.what()).find("'..'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("parent of the current directory"), std::string::npos) << e.what();
  }
}

TEST_F(IoTest, RefusesWhatWavetankDidNotWrite) {
  put("file.txt", "mine");
  EXPECT_THROW(check_output_dir("file.txt", true), OutputRefused);
  fs::create_directories("empty");
  EXPECT_THROW(check_output_dir("empty", true), OutputRefused);
  put("folder/a.txt", "a");
  EXPECT_THROW(check_output_dir("folder", true), OutputRefused);
  put("foreign_meta/meta.json", R"({"written_by": "someone else", "files": []})");
  EXPECT_THROW(check_output_dir("foreign_meta", true), OutputRefused);
  put("no_manifest/meta.json", R"({"written_by": "wavetank"})");
  EXPECT_THROW(check_output_dir("no_manifest", true), OutputRefused);
  put("escaping/meta.json", R"({"written_by": "wavetank", "files": ["../x", "meta.json"]})");
  EXPECT_THROW(check_output_dir("escaping", true), OutputRefused);
  EXPECT_EQ(slurp("file.txt"), "mine");
  EXPECT_EQ(slurp("folder/a.txt"), "a");
}

TEST_F(IoTest, CommitWritesMarkerAndRecursiveManifest) {
  OutputDir out("res", false);
  const fs::path partial = out.partial();
  EXPECT_NE(partial.filename().string().find("res.partial-" + std::to_string(::getpid()) + "-"), std::string::npos);
  EXPECT_TRUE(fs::is_regular_file(partial / kPartialMarker));
  EXPECT_TRUE(fs::exists("res.wavetank-lock"));
  put(out.path("a.csv"), "a");
  put(out.path("sub/b.npy"), "b");
  put(out.path("sub/meta.json"), R"({"kind": "nested"})");
  put(out.path("meta.json"), R"({"kind": "top"})");
  out.commit();
  EXPECT_FALSE(fs::exists(partial));
  EXPECT_FALSE(fs::exists("res.wavetank-lock"));
  EXPECT_FALSE(fs::exists(fs::path("res") / kPartialMarker));
  const auto m = meta_of("res");
  EXPECT_EQ(m["written_by"], "wavetank");
  EXPECT_EQ(m["kind"], "top");
  EXPECT_EQ(m["files"], nlohmann::json({"a.csv", "meta.json", "sub/b.npy", "sub/meta.json"}));
  const auto n = meta_of("res/sub");
  EXPECT_EQ(n["written_by"], "wavetank");
  EXPECT_EQ(n["files"], nlohmann::json({"b.npy", "meta.json"}));
  EXPECT_EQ(check_output_dir("res", true), Existing::wavetank);
  EXPECT_THROW(check_output_dir("res", false), OutputRefused);
}

TEST_F(IoTest, CommitWithoutMetaJsonIsAProgrammingError) {
  OutputDir out("res", false);
  put(out.path("a.csv"), "a");
  EXPECT_THROW(out.commit(), std::logic_error);
}

TEST_F(IoTest, ReplaceSwapsInAndRemovesOnlyTheOldResultsFiles) {
  make_result("res", {"old.csv", "raw/old.npy"});
  put("res.sibling.txt", "unrelated");
  EXPECT_THROW(make_result("res", {"new.csv"}), OutputRefused);  // no --force
  EXPECT_TRUE(fs::exists("res/old.csv"));
  make_result("res", {"new.csv"}, true);
  EXPECT_TRUE(fs::exists("res/new.csv"));
  EXPECT_FALSE(fs::exists("res/old.csv"));
  EXPECT_FALSE(fs::exists("res/raw"));
  EXPECT_EQ(slurp("res.sibling.txt"), "unrelated");
  for (const auto& e : fs::directory_iterator("."))
    EXPECT_EQ(e.path().filename().string().find("res.partial"), std::string::npos) << e.path();
}

TEST_F(IoTest, UserFileInAResultIsRefusedEvenWithForce) {
  make_result("res", {"a.csv"});
  put("res/notes.txt", "mine");
  try {
    OutputDir out("res", true);
    FAIL() << "not refused";
  } catch (const OutputRefused& e) {
    EXPECT_NE(std::string(e.what()).find("notes.txt"), std::string::npos) << e.what();
  }
  EXPECT_EQ(slurp("res/notes.txt"), "mine");
  EXPECT_TRUE(fs::exists("res/a.csv"));
  EXPECT_EQ(foreign_entries("res", meta_of("res")["files"].get<std::vector<std::string>>()),
            std::vector<std::string>{"notes.txt"});
}

TEST_F(IoTest, AFolderReplacedByASymlinkIsNeverFollowed) {
  make_result("res", {"sub/f.csv"});
  put("elsewhere/f.csv", "not wavetank's");
  fs::remove_all("res/sub");
  fs::create_directory_symlink(fs::absolute("elsewhere"), "res/sub");
  EXPECT_THROW(OutputDir("res", true), OutputRefused);
  EXPECT_EQ(slurp("elsewhere/f.csv"), "not wavetank's");
}

TEST_F(IoTest, FileAddedDuringTheRunIsNotLost) {
  make_result("res", {"a.csv"});
  OutputDir out("res", true);
  put(out.path("meta.json"), "{}");
  put("res/added_while_running.txt", "mine");
  EXPECT_THROW(out.commit(), OutputRefused);
  EXPECT_EQ(slurp("res/added_while_running.txt"), "mine");
  EXPECT_TRUE(fs::exists("res/a.csv"));
}

TEST_F(IoTest, LegacyResultNeedsForce) {
  put("old/meta.json", R"({"provenance": {"git_revision": "abc"}})");
  put("old/series.csv", "t\n");
  EXPECT_THROW(check_output_dir("old", false), OutputRefused);
  EXPECT_EQ(check_output_dir("old", true), Existing::legacy);
  make_result("old", {"new.csv"}, true);
  EXPECT_FALSE(fs::exists("old/series.csv"));
  EXPECT_EQ(meta_of("old")["written_by"], "wavetank");
}

TEST_F(IoTest, SecondWriterIsRefusedWhileTheFirstHoldsTheLock) {
  OutputDir first("res", false);
  EXPECT_EQ(std::stol(slurp("res.wavetank-lock")), static_cast<long>(::getpid()));
  try {
    OutputDir second("res", true);
    FAIL() << "second writer not refused";
  } catch (const OutputRefused& e) {
    EXPECT_NE(std::string(e.what()).find("is being written by another wavetank run (pid " +
                                         std::to_string(::getpid()) + ")"),
              std::string::npos)
        << e.what();
  }
  put(first.path("meta.json"), "{}");
  first.commit();
  EXPECT_EQ(check_output_dir("res", true), Existing::wavetank);
}

TEST_F(IoTest, AForeignFileWithTheLockNameIsNeitherUsedNorRemoved) {
  put("res.wavetank-lock", "my own file called so\n");
  EXPECT_THROW(OutputDir("res", false), OutputRefused);
  EXPECT_EQ(slurp("res.wavetank-lock"), "my own file called so\n");
}

TEST_F(IoTest, UncommittedWriterRemovesOnlyItsOwnPartial) {
  make_result("res", {"a.csv"});
  std::string partial;
  {
    OutputDir out("res", true);
    partial = out.partial();
    put(out.path("half.csv"), "x");
  }
  EXPECT_FALSE(fs::exists(partial));
  EXPECT_FALSE(fs::exists("res.wavetank-lock"));
  EXPECT_TRUE(fs::exists("res/a.csv"));
}

TEST_F(IoTest, StalePartialOfADeadRunIsRemovedUnmarkedOnesStay) {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ASSERT_GT(child, 0);
  ::waitpid(child, nullptr, 0);  // a pid that is surely dead now
  const fs::path target = fs::current_path() / "res";
  const fs::path stale = target.string() + ".partial-" + std::to_string(child) + "-0123456789abcdef";
  put(stale / kPartialMarker, "pid " + std::to_string(child) + "\nstarted x\ntarget " + target.string() + "\n");
  put(stale / "half.csv", "x");
  const fs::path unmarked = target.string() + ".partial-x";
  put(unmarked / "keep.txt", "keep");
  const fs::path other_target = target.string() + ".partial-" + std::to_string(child) + "-fedcba9876543210";
  put(other_target / kPartialMarker, "pid " + std::to_string(child) + "\nstarted x\ntarget /elsewhere\n");
  ::testing::internal::CaptureStderr();
  { OutputDir out("res", false); }
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_NE(err.find("removed stale partial directory " + stale.string() + " left by pid " + std::to_string(child)),
            std::string::npos)
      << err;
  EXPECT_EQ(slurp(unmarked / "keep.txt"), "keep");
  EXPECT_NE(err.find(unmarked.string()), std::string::npos) << err;
  EXPECT_TRUE(fs::exists(other_target / kPartialMarker));
}

// A run killed between mkdir and writing its marker leaves an empty partial,
// or one with an empty marker: removed; one holding anything else stays.
TEST_F(IoTest, PartialKilledBeforeItsMarkerIsRemovedOnlyWhenEmpty) {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ASSERT_GT(child, 0);
  ::waitpid(child, nullptr, 0);
  const fs::path target = fs::current_path() / "res";
  const std::string stem = target.string() + ".partial-" + std::to_string(child) + "-";
  const fs::path empty = stem + "0000000000000001", blank_marker = stem + "0000000000000002",
                 with_data = stem + "0000000000000003";
  fs::create_directories(empty);
  put(blank_marker / kPartialMarker, "");
  put(with_data / "keep.txt", "keep");
  ::testing::internal::CaptureStderr();
  { OutputDir out("res", false); }
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_FALSE(fs::exists(empty));
  EXPECT_FALSE(fs::exists(blank_marker));
  EXPECT_NE(err.find("removed stale partial directory " + empty.string()), std::string::npos) << err;
  EXPECT_EQ(slurp(with_data / "keep.txt"), "keep");
  EXPECT_NE(err.find("left " + with_data.string() + " in place"), std::string::npos) << err;
}

TEST_F(IoTest, PartialOfALiveRunIsLeftAlone) {
  const fs::path target = fs::current_path() / "res";
  // pid 1 is alive (init), and is never this target's writer
  const fs::path live = target.string() + ".partial-1-0123456789abcdef";
  put(live / kPartialMarker, "pid 1\nstarted x\ntarget " + target.string() + "\n");
  { OutputDir out("res", false); }
  EXPECT_TRUE(fs::exists(live / kPartialMarker));
}

TEST_F(IoTest, OutputFileReplacesOnlyItsOwnKindWithForce) {
  const FileKind kind{"a test file written by wavetank",
                      [](const std::string& p) { return slurp(p).rfind("WAVETANK\n", 0) == 0; }};
  put("mine.txt", "my data\n");
  EXPECT_THROW(OutputFile("mine.txt", true, kind), OutputRefused);
  EXPECT_EQ(slurp("mine.txt"), "my data\n");
  EXPECT_THROW(OutputFile("dir/", true, kind), OutputRefused);
  fs::create_directories("adir");
  EXPECT_THROW(OutputFile("adir", true, kind), OutputRefused);
  {
    OutputFile f("out.txt", false, kind);
    EXPECT_TRUE(fs::exists("out.txt.wavetank-lock"));
    put(f.temp_path(), "WAVETANK\none\n");
    EXPECT_FALSE(fs::exists("out.txt"));
    f.commit();
  }
  EXPECT_EQ(slurp("out.txt"), "WAVETANK\none\n");
  EXPECT_FALSE(fs::exists("out.txt.wavetank-lock"));
  EXPECT_THROW(OutputFile("out.txt", false, kind), OutputRefused);
  {
    OutputFile f("out.txt", true, kind);
    put(f.temp_path(), "WAVETANK\ntwo\n");
    f.commit();
  }
  EXPECT_EQ(slurp("out.txt"), "WAVETANK\ntwo\n");
  std::string temp;
  {
    OutputFile f("out.txt", true, kind);
    temp = f.temp_path();
    put(temp, "WAVETANK\nhalf");
  }  // not committed: the temporary file goes, the old file stays
  EXPECT_FALSE(fs::exists(temp));
  EXPECT_EQ(slurp("out.txt"), "WAVETANK\ntwo\n");
}

TEST(IoManifest, ListAndForeignEntries) {
  const fs::path d = fs::temp_directory_path() / ("wt_io_manifest_" + std::to_string(::getpid()));
  fs::remove_all(d);
  put(d / "a", "a");
  put(d / "s/b", "b");
  fs::create_directories(d / "s/empty");
  fs::create_symlink("a", d / "link");
  EXPECT_EQ(list_files(d.string()), (std::vector<std::string>{"a", "link", "s/b"}));
  EXPECT_EQ(foreign_entries(d.string(), {"a", "s/b"}), (std::vector<std::string>{"link", "s/empty/"}));
  EXPECT_EQ(foreign_entries(d.string(), {"a", "s/b", "link", "s/empty/x"}), (std::vector<std::string>{"link"}));
  fs::remove_all(d);
}

}  // namespace
}  // namespace wavetank::io
