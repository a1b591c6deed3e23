// The GUI tests (QTest, offscreen). One executable; ctest runs each test class as its own test:
// `widgets_tests <Class> [QTest options]`, or every class with no argument.
#include <QApplication>
#include <QtTest/QtTest>
#include <cstring>
#include <functional>
#include <map>
#include <memory>

#include "evolution_test.hpp"
#include "history_files_test.hpp"
#include "main_window3d_test.hpp"
#include "main_window_test.hpp"
#include "roughness_sweep_test.hpp"

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  const std::map<std::string, std::function<std::unique_ptr<QObject>()>> classes = {
      {"MainWindowTest", [] { return std::make_unique<walklab::test::MainWindowTest>(); }},
      {"MainWindow3DTest", [] { return std::make_unique<walklab::test::MainWindow3DTest>(); }},
      {"EvolutionTest", [] { return std::make_unique<walklab::test::EvolutionTest>(); }},
      {"HistoryFilesTest", [] { return std::make_unique<walklab::test::HistoryFilesTest>(); }},
      {"RoughnessSweepTest", [] { return std::make_unique<walklab::test::RoughnessSweepTest>(); }},
  };
  std::vector<std::string> chosen;
  int first_option = 1;
  if (argc > 1 && classes.count(argv[1])) {
    chosen.push_back(argv[1]);
    first_option = 2;
  } else {
    for (const auto& [name, make] : classes) chosen.push_back(name);
  }
  // QTest reads its own options after the program name.
  std::vector<char*> args = {argv[0]};
  for (int i = first_option; i < argc; ++i) args.push_back(argv[i]);
  int failures = 0;
  for (const std::string& name : chosen) {
    auto test = classes.at(name)();
    failures += QTest::qExec(test.get(), static_cast<int>(args.size()), args.data());
  }
  return failures == 0 ? 0 : 1;
}
