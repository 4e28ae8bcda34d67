#pragma once
// A test-only driver behind `trestle --test-strokes N`: once a project is open, it paints N
// strokes, one every interval, through the same document path as the brush (LabelHistory ->
// project journal), and prints "committed <id> <points> <journal-ms>" on stdout after each edit
// is journaled. The crash test kills the process at a random moment and checks that every
// printed stroke is in the reopened project.

#include <QObject>

class QTimer;

namespace trestle::gui
{

class MainWindow;

class StrokeScript : public QObject
{
  Q_OBJECT

public:
  StrokeScript(MainWindow* window, int strokes, int intervalMs);

private:
  void paintNext();

  MainWindow* window_;
  int remaining_;
  int done_ = 0;
  QTimer* timer_;
};

} // namespace trestle::gui
