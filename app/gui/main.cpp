// vgyro: the virtual gyroscope desktop application.
//   vgyro [FILE | --simulate PRESET [--seed N]] [--session FILE] [--q Q]
//         [--screenshot OUT.png [--size WxH] [--tab NAME] [--wait S]]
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
#include <vector>

namespace {

// Listens from before the load starts (a load can fail at once, e.g. a bad session file) until
// the window shows a fusion result or the load fails.
class PictureWaiter {
public:
    explicit PictureWaiter(vgyro::ui::MainWindow& window) {
        QObject::connect(&window, &vgyro::ui::MainWindow::resultShown, &loop_, [this, &window] {
            if (!window.isBusy()) {
                shown_ = true;
                loop_.quit();
            }
        });
        QObject::connect(&window, &vgyro::ui::MainWindow::loadFailed, &loop_,
                         [this](const QString& message) {
                             failure_ = message;
                             loop_.quit();
                         });
    }

    // True once a result is shown; false on a failure (failure() says why) or a timeout.
    bool wait(int timeoutMs) {
        if (!shown_ && failure_.isEmpty()) {
            QTimer::singleShot(timeoutMs, &loop_, &QEventLoop::quit);
            loop_.exec();
        }
        return shown_;
    }
    QString failure() const { return failure_; }

private:
    QEventLoop loop_;
    bool shown_ = false;
    QString failure_;
};

// QGuiApplication takes "-session ID" / "--session ID" for the X11 session manager and removes
// it from the arguments: vgyro's own --session would never reach the parser. The copy given
// to Qt spells it kSessionArgument instead.
constexpr const char* kSessionArgument = "--vgyro-session";

std::vector<char*> argumentsForQt(int argc, char** argv) {
    std::vector<char*> arguments(argv, argv + argc);
    for (int i = 1; i + 1 < argc; ++i) {
        if (std::strcmp(argv[i], "--session") == 0 || std::strcmp(argv[i], "-session") == 0) {
            arguments[static_cast<std::size_t>(i)] = const_cast<char*>(kSessionArgument);
        }
    }
    arguments.push_back(nullptr); // argv[argc] is a null pointer
    return arguments;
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
    std::vector<char*> qtArguments = argumentsForQt(argc, argv);
    int qtArgc = argc;
    QApplication app(qtArgc, qtArguments.data());
    QApplication::setOrganizationName(QStringLiteral("vgyro"));
    QApplication::setApplicationName(QStringLiteral("vgyro"));
    QApplication::setApplicationVersion(QStringLiteral(VGYRO_VERSION));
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
    // An overnight recording takes minutes on a shared 2-core machine.
    const QCommandLineOption waitS(
        QStringLiteral("wait"),
        QStringLiteral("--screenshot: seconds to wait for the picture and for the tab's results"),
        QStringLiteral("seconds"), QStringLiteral("120"));
    QCommandLineOption sessionForQt(QString::fromLatin1(kSessionArgument + 2), QString(),
                                    QStringLiteral("file"));
    sessionForQt.setFlags(QCommandLineOption::HiddenFromHelp);
    parser.addOptions(
        {simulate, seed, session, sessionForQt, qOmega, screenshot, size, tab, waitS});
    parser.process(app);
    const bool hasSession = parser.isSet(session) || parser.isSet(sessionForQt);
    const QString sessionPath =
        parser.isSet(sessionForQt) ? parser.value(sessionForQt) : parser.value(session);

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
    PictureWaiter picture(window);
    if (hasSession) {
        window.openSession(sessionPath);
    } else if (parser.isSet(simulate)) {
        window.simulate(parser.value(simulate), parser.value(seed).toULongLong());
    } else if (!parser.positionalArguments().isEmpty()) {
        window.openFile(parser.positionalArguments().constFirst());
    }

    if (!parser.isSet(screenshot)) {
        return QApplication::exec();
    }
    const bool hasData =
        hasSession || parser.isSet(simulate) || !parser.positionalArguments().isEmpty();
    bool waitIsNumber = false;
    const double waitSeconds = parser.value(waitS).toDouble(&waitIsNumber);
    if (!waitIsNumber || !(waitSeconds > 0.0) || waitSeconds > 86400.0) {
        std::fprintf(stderr, "vgyro: --wait: expected seconds in (0, 86400], got '%s'\n",
                     qPrintable(parser.value(waitS)));
        return 1;
    }
    const auto timeoutMs = static_cast<int>(waitSeconds * 1000.0);
    if (hasData && !picture.wait(timeoutMs)) {
        std::fprintf(stderr, "vgyro: --screenshot: no picture: %s\n",
                     picture.failure().isEmpty() ? "the load timed out"
                                                 : qPrintable(picture.failure()));
        return 1;
    }
    if (parser.value(tab) == QLatin1String("allan")) {
        waitForView(*window.allanView(), &vgyro::ui::AllanView::computed, timeoutMs);
    }
    if (parser.value(tab) == QLatin1String("tuning")) {
        waitForView(*window.tuningView(), &vgyro::ui::TuningView::computed, timeoutMs);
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
