// vgyro: the virtual gyroscope desktop application.
//   vgyro [FILE | --simulate PRESET [--seed N]] [--session FILE] [--q Q]
//         [--screenshot OUT.png [--size WxH]]
#include "ui/main_window.hpp"
#include "ui/panels/filter_panel.hpp"
#include "ui/views/allan_view.hpp"
#include "ui/views/tuning_view.hpp"

#include <QApplication>
#include <QCommandLineParser>
#include <QEventLoop>
#include <QIcon>
#include <QImage>
#include <QTimer>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace {

// Waits until the window shows a fusion result (or a load fails); false on a timeout.
bool waitForPicture(vgyro::ui::MainWindow& window, int timeoutMs) {
    QEventLoop loop;
    bool shown = false;
    QObject::connect(&window, &vgyro::ui::MainWindow::resultShown, &loop, [&] {
        if (!window.isBusy()) {
            shown = true;
            loop.quit();
        }
    });
    QObject::connect(&window, &vgyro::ui::MainWindow::loadFailed, &loop, &QEventLoop::quit);
    QTimer::singleShot(timeoutMs, &loop, &QEventLoop::quit);
    loop.exec();
    return shown;
}

// Waits while a tab computed in the background (Allan, Tuning) is still at work.
template <typename View>
void waitForView(const View& view, void (View::*computed)(), int timeoutMs) {
    QEventLoop loop;
    QObject::connect(&view, computed, &loop, &QEventLoop::quit);
    QTimer::singleShot(timeoutMs, &loop, &QEventLoop::quit);
    if (view.isComputing()) {
        loop.exec();
    }
}

} // namespace

int main(int argc, char** argv) {
    // A screenshot needs no display: render offscreen unless the user chose a platform.
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--screenshot") == 0 && !std::getenv("QT_QPA_PLATFORM")) {
            setenv("QT_QPA_PLATFORM", "offscreen", 1);
        }
    }
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("vgyro"));
    QApplication::setApplicationName(QStringLiteral("vgyro"));
    QApplication::setApplicationVersion(QStringLiteral("0.2"));
    QApplication::setWindowIcon(QIcon(QStringLiteral(":/vgyro/vgyro.svg")));

    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "The virtual gyroscope: fuses a MEMS gyro array with the direct and the differencing "
        "Kalman models."));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(QStringLiteral("file"),
                                 QStringLiteral("a recording (CSV or .mat)"));
    const QCommandLineOption simulate(
        QStringLiteral("simulate"),
        QStringLiteral("simulate a preset (e.g. table5-turntable-swing)"),
        QStringLiteral("preset"));
    const QCommandLineOption seed(QStringLiteral("seed"), QStringLiteral("simulation seed"),
                                  QStringLiteral("n"), QStringLiteral("1"));
    const QCommandLineOption session(QStringLiteral("session"),
                                     QStringLiteral("open a session file"), QStringLiteral("file"));
    const QCommandLineOption qOmega(QStringLiteral("q"), QStringLiteral("q_omega [deg/h]"),
                                    QStringLiteral("value"));
    const QCommandLineOption screenshot(
        QStringLiteral("screenshot"),
        QStringLiteral("render the window after loading into a PNG and exit"),
        QStringLiteral("png"));
    const QCommandLineOption size(QStringLiteral("size"),
                                  QStringLiteral("window size for --screenshot"),
                                  QStringLiteral("WxH"), QStringLiteral("1600x1000"));
    const QCommandLineOption tab(QStringLiteral("tab"),
                                 QStringLiteral("tab to show: time, bode, allan or tuning"),
                                 QStringLiteral("name"), QStringLiteral("time"));
    parser.addOptions({simulate, seed, session, qOmega, screenshot, size, tab});
    parser.process(app);

    vgyro::ui::MainWindow window;
    if (parser.isSet(qOmega)) {
        bool ok = false;
        const double q = parser.value(qOmega).toDouble(&ok);
        if (!ok || !(q > 0.0)) {
            std::fprintf(stderr, "vgyro: --q: expected a number > 0, got '%s'\n",
                         qPrintable(parser.value(qOmega)));
            return 2;
        }
        window.filterPanel()->setQOmega(q);
    }
    if (parser.isSet(screenshot)) {
        const QStringList wh = parser.value(size).split(QLatin1Char('x'));
        window.resize(wh.value(0).toInt() > 0 ? wh.value(0).toInt() : 1600,
                      wh.value(1).toInt() > 0 ? wh.value(1).toInt() : 1000);
    }
    if (!window.showTab(parser.value(tab))) {
        std::fprintf(stderr, "vgyro: --tab: expected time, bode, allan or tuning, got '%s'\n",
                     qPrintable(parser.value(tab)));
        return 2;
    }
    window.show();
    if (parser.isSet(session)) {
        window.openSession(parser.value(session));
    } else if (parser.isSet(simulate)) {
        window.simulate(parser.value(simulate), parser.value(seed).toULongLong());
    } else if (!parser.positionalArguments().isEmpty()) {
        window.openFile(parser.positionalArguments().constFirst());
    }

    if (!parser.isSet(screenshot)) {
        return QApplication::exec();
    }
    const bool hasData =
        parser.isSet(session) || parser.isSet(simulate) || !parser.positionalArguments().isEmpty();
    if (hasData && !waitForPicture(window, 120000)) {
        std::fprintf(stderr, "vgyro: --screenshot: no picture (the load failed or timed out)\n");
        return 1;
    }
    if (parser.value(tab) == QLatin1String("allan")) {
        waitForView(*window.allanView(), &vgyro::ui::AllanView::computed, 120000);
    }
    if (parser.value(tab) == QLatin1String("tuning")) {
        waitForView(*window.tuningView(), &vgyro::ui::TuningView::computed, 120000);
    }
    QApplication::processEvents();
    const QString path = parser.value(screenshot);
    if (!window.grab().save(path)) {
        std::fprintf(stderr, "vgyro: --screenshot: cannot write %s\n", qPrintable(path));
        return 1;
    }
    std::printf("%s\n", qPrintable(path));
    return 0;
}
