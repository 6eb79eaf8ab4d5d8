// A test fixture with a folder of its own, made before each test and removed after it.
#pragma once

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace facet::testing {

class FolderTest : public ::testing::Test {
  protected:
    explicit FolderTest(const std::string& prefix)
        : dir_(std::filesystem::temp_directory_path() / (prefix + std::to_string(::getpid()))) {}
    void SetUp() override { std::filesystem::create_directories(dir_); }
    void TearDown() override { std::filesystem::remove_all(dir_); }

    // Writes `content` to the file `name` of the folder; returns its path.
    std::string file(const std::string& name, const std::string& content) {
        const std::filesystem::path p = dir_ / name;
        std::ofstream(p, std::ios::binary) << content;
        return p.string();
    }

    std::filesystem::path dir_;
};

}  // namespace facet::testing
