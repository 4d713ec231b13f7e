// A temporary folder for scene files written by a test, removed with the test: tests write
// nowhere else (STYLE.md "Tests write into a temporary folder").
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace oitref::test {

class TempSceneDir {
public:
    TempSceneDir() {
        const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = std::filesystem::temp_directory_path() /
               ("oitref-scenes-" + std::to_string(::getpid()) + "-" + info->test_suite_name() +
                "-" + info->name());
        std::filesystem::remove_all(dir_);
        std::filesystem::create_directories(dir_);
    }
    ~TempSceneDir() { std::filesystem::remove_all(dir_); }
    TempSceneDir(const TempSceneDir&) = delete;
    TempSceneDir& operator=(const TempSceneDir&) = delete;

    const std::filesystem::path& path() const { return dir_; }

    std::filesystem::path write(const std::string& name, const std::string& text) const {
        const std::filesystem::path file = dir_ / name;
        std::ofstream(file, std::ios::binary) << text;
        return file;
    }

private:
    std::filesystem::path dir_;
};

}  // namespace oitref::test
