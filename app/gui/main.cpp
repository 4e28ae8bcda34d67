// trestle: the desktop application. `trestle FILE` opens a cloud or a .trestle project;
// `trestle --screenshot OUT.png FILE` renders a cloud to a PNG and exits.

#include "MainWindow.h"
#include "PreferencesDialog.h"
#include "Screenshot.h"
#include "StrokeScript.h"
#include "core/util/DataPaths.h"
#include "translations/TranslationCatalog.h"
#include "widgets/CloudView.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QIcon>
#include <QRegularExpression>
#include <QTimer>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

namespace
{
/// --help and --version print text and exit: they must work without a display.
bool wantsTextOnly(int argc, char** argv)
{
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "-h" || arg == "--help" || arg == "--help-all" || arg == "-v" || arg == "--version")
      return true;
  }
  return false;
}

bool haveDisplay()
{
  return std::getenv("DISPLAY") || std::getenv("WAYLAND_DISPLAY") || std::getenv("QT_QPA_PLATFORM");
}
} // namespace

int main(int argc, char** argv)
{
  trestle::widgets::CloudView::installSurfaceFormat();
  const bool textOnly = wantsTextOnly(argc, argv);
  if (!textOnly && !haveDisplay())
  {
    std::fprintf(stderr,
                 "trestle: no display (DISPLAY is not set); run it under a desktop "
                 "session or xvfb-run, or use trestle-cli for headless work\n");
    return 3;
  }
  std::unique_ptr<QCoreApplication> application = textOnly
                                                    ? std::make_unique<QCoreApplication>(argc, argv)
                                                    : std::make_unique<QApplication>(argc, argv);
  QCoreApplication& app = *application;
  QCoreApplication::setApplicationName("trestle");
  QCoreApplication::setOrganizationName("Trestle");
  QCoreApplication::setApplicationVersion(TRESTLE_VERSION);
  if (auto* gui = qobject_cast<QApplication*>(&app))
  {
    // Lets the desktop match windows to org.trestle.Trestle.desktop (its icon, its name).
    QGuiApplication::setDesktopFileName(QStringLiteral("org.trestle.Trestle"));
    // The PNG sizes of the source tree (a build not installed), else the installed hicolor icon.
    // Not the SVG: Qt's SVG Tiny renderer has no <pattern> and warns about the icon's dots.
    QIcon icon;
    for (int size : { 16, 32, 48, 64, 128, 256 })
      if (const auto png = trestle::findDataFile("icons/trestle-" + std::to_string(size) + ".png"))
        icon.addFile(QString::fromStdString(png->string()), QSize(size, size));
    if (icon.isNull())
      icon = QIcon::fromTheme(QStringLiteral("trestle"));
    gui->setWindowIcon(icon);
  }
  // Before any text is made (--help too): --lang, else Preferences, else the system locale.
  trestle::TranslationCatalog::installForApplication(app);

  QCommandLineParser parser;
  parser.setApplicationDescription(QCoreApplication::translate(
    "main",
    "Trestle - annotation and review of bridge point clouds.\n"
    "Opens FILE (PLY, LAS, LAZ, PCD, XYZ/TXT/CSV, or a .trestle project) when given. Mouse: left drag "
    "rotates, middle drag "
    "pans, wheel zooms; Help > Keyboard shortcuts lists the keys.\n\n"
    "Example: trestle --screenshot bridge.png --size 1280x800 --color class bridge.ply"));
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument(
    "FILE",
    QCoreApplication::translate("main", "Point cloud or .trestle project to open."),
    "[FILE]");
  QCommandLineOption screenshot(
    "screenshot",
    QCoreApplication::translate("main", "Render FILE (whole cloud) to the PNG OUT and exit."),
    "OUT");
  QCommandLineOption size(
    "size",
    QCoreApplication::translate("main", "Screenshot size in pixels (default 1280x800)."),
    "WxH",
    "1280x800");
  QCommandLineOption color(
    "color",
    QCoreApplication::translate(
      "main",
      "Screenshot colour mode: rgb, intensity, elevation, class, prediction (default: class if "
      "labelled, else rgb, intensity, elevation)."),
    "MODE");
  QCommandLineOption view(
    "view",
    QCoreApplication::translate("main", "Screenshot view: top, front, side, iso (default iso)."),
    "VIEW",
    "iso");
  QCommandLineOption edl(
    "edl",
    QCoreApplication::translate("main", "Screenshot eye-dome lighting: on or off (default on)."),
    "on|off");
  QCommandLineOption pointSize(
    "point-size",
    QCoreApplication::translate("main", "Screenshot point size in pixels (default 2)."),
    "PIXELS",
    "2");
  QCommandLineOption model(
    "model",
    QCoreApplication::translate(
      "main",
      "Model file for Jobs > Predict and Fine-tune (default: the shipped models/bridge-spt.tmodel, "
      "or $TRESTLE_MODEL)."),
    "FILE");
  // Test hooks: the crash test drives strokes into a project and kills the process.
  QCommandLineOption testStrokes(
    "test-strokes",
    QCoreApplication::translate(
      "main",
      "Testing: once the project FILE is open, paint N strokes through the label history and "
      "print \"committed ID POINTS MS\" after each is journaled."),
    "N");
  QCommandLineOption testInterval(
    "test-stroke-interval",
    QCoreApplication::translate("main",
                                "Testing: milliseconds between --test-strokes (default 50)."),
    "MS",
    "50");
  testStrokes.setFlags(QCommandLineOption::HiddenFromHelp);
  testInterval.setFlags(QCommandLineOption::HiddenFromHelp);
  QCommandLineOption language(
    "lang",
    QCoreApplication::translate(
      "main",
      "Interface language, e.g. ko or en (default: Edit > Preferences, else the system "
      "locale)."),
    "CODE");
  parser.addOption(language);
  parser.addOptions(
    { screenshot, size, color, view, edl, pointSize, model, testStrokes, testInterval });
  parser.process(app);
  const QStringList files = parser.positionalArguments();

  if (parser.isSet(screenshot))
  {
    if (files.size() != 1)
    {
      std::fprintf(stderr, "trestle: --screenshot needs exactly one FILE (see --help)\n");
      return 2;
    }
    trestle::gui::ScreenshotRequest request;
    request.input = files.front();
    request.output = parser.value(screenshot);
    const auto match = QRegularExpression("^(\\d+)x(\\d+)$").match(parser.value(size));
    if (!match.hasMatch() || match.captured(1).toInt() < 16 || match.captured(2).toInt() < 16)
    {
      std::fprintf(stderr, "trestle: --size wants WIDTHxHEIGHT, e.g. 1280x800\n");
      return 2;
    }
    request.size = QSize(match.captured(1).toInt(), match.captured(2).toInt());
    request.colorMode = parser.value(color);
    request.view = parser.value(view);
    if (parser.isSet(edl))
    {
      const QString value = parser.value(edl).toLower();
      if (value != "on" && value != "off")
      {
        std::fprintf(stderr, "trestle: --edl wants on or off\n");
        return 2;
      }
      request.eyeDome = value == "on";
    }
    bool ok = false;
    request.pointSize = parser.value(pointSize).toDouble(&ok);
    if (!ok || request.pointSize < 1 || request.pointSize > 10)
    {
      std::fprintf(stderr, "trestle: --point-size wants a number from 1 to 10\n");
      return 2;
    }
    return trestle::gui::takeScreenshot(request);
  }
  if (files.size() > 1)
  {
    std::fprintf(stderr, "trestle: give at most one FILE (see --help)\n");
    return 2;
  }

  if (parser.isSet(model))
    qputenv("TRESTLE_MODEL", parser.value(model).toLocal8Bit());
  trestle::gui::MainWindow window;
  trestle::gui::PreferencesDialog::addToMenu(window);
  if (parser.isSet(testStrokes))
  {
    bool ok = false;
    const int strokes = parser.value(testStrokes).toInt(&ok);
    bool intervalOk = false;
    const int interval = parser.value(testInterval).toInt(&intervalOk);
    if (!ok || strokes < 1 || !intervalOk || interval < 0 || files.size() != 1)
    {
      std::fprintf(stderr, "trestle: --test-strokes wants a count >= 1 and a project FILE\n");
      return 2;
    }
    new trestle::gui::StrokeScript(&window, strokes, interval);
  }
  window.resize(1280, 860);
  window.show();
  if (!files.isEmpty())
  {
    const QString file = files.front();
    QTimer::singleShot(0, &window, [&window, file] { window.openFile(file); });
  }
  return app.exec();
}
