#include <QApplication>
#include <QLabel>

int main(int argc, char** argv)
{
  QApplication app(argc, argv);
  QLabel label("Trestle");
  label.show();
  return app.exec();
}
