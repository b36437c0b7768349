// Tests of reading input files: devices, folders and oversized files are refused, not read
// (deck/card_reader.hpp read_input_file; guards issue 22, "Hangs": a deck or INCLUDE of /dev/zero
// read without end). The device and folder cases for INCLUDE and HULL_FILE are bad decks in
// tests/bad_decks/ (include_device, include_folder, hull_file_device).
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.hpp"
#include "deck/card_reader.hpp"
#include "deck/parse.hpp"

using namespace seastrip;
namespace fs = std::filesystem;

TEST_CASE("input files: a device or a folder is refused, at once, with what it is") {
  std::string text;
  CHECK(deck::read_input_file("/dev/zero", text) ==
        "\"/dev/zero\" is a character device, not a file; only regular files are read");
  CHECK(text.empty());
  CHECK(deck::read_input_file(fs::temp_directory_path(), text).find("is a folder, not a file") != std::string::npos);
  Diagnostics diag;
  std::string message;
  try {
    (void)deck::read_deck("/dev/urandom", diag);
  } catch (const IoError& e) {
    message = e.what();
  }
  CHECK(message ==
        "/dev/urandom: not read as a deck: \"/dev/urandom\" is a character device, not a file; only "
        "regular files are read");
}

TEST_CASE("input files: a file beyond the documented 16 MiB limit is refused, one at the limit is read") {
  const fs::path dir = fs::temp_directory_path() / "seastrip_input_size_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path big = dir / "big.dat";
  std::ofstream(big) << "LPP 10\n";
  fs::resize_file(big, deck::max_input_file_bytes + 1);  // sparse: costs no disk
  std::string text;
  // (built with += : GCC 12 warns falsely on operator+ of strings here)
  std::string expected = "\"";
  expected += big.string();
  expected +=
      "\" is larger than the limit of 16777216 bytes (16 MiB) for a deck, INCLUDE or HULL_FILE file "
      "(16777217 bytes)";
  CHECK(deck::read_input_file(big, text) == expected);
  fs::resize_file(big, deck::max_input_file_bytes);
  CHECK(deck::read_input_file(big, text).empty());
  CHECK(text.size() == deck::max_input_file_bytes);
  CHECK(text.rfind("LPP 10\n", 0) == 0);
  // through INCLUDE: a file:line:col error on the file name
  fs::resize_file(big, deck::max_input_file_bytes + 1);
  Diagnostics diag;
  (void)deck::read_deck_from_text((dir / "main.dat").string(), "LPP 10\nINCLUDE big.dat\n", diag);
  REQUIRE(diag.n_errors() >= 1);
  std::string located = "main.dat:2:9: error: INCLUDE: \"";
  located += big.string();
  located += "\" is larger than the limit";
  CHECK(diag.render().find(located) != std::string::npos);
  fs::remove_all(dir);
}
