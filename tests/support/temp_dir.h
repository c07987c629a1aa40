#pragma once
// A fresh folder per test (named after the suite, the test and the process), removed afterwards:
// derive a fixture from it and write files at path("name").
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

namespace rhap::test {

class TempDirTest : public ::testing::Test {
 public:
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("rhap_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" +
            std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

}  // namespace rhap::test
