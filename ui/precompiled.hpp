// The headers most of ui/ includes, parsed once per build (target_precompile_headers):
// Qt's widgets and Qwt's plot cost seconds per source file otherwise.
#pragma once

#include <Eigen/Core>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QObject>
#include <QPushButton>
#include <QString>
#include <QVBoxLayout>
#include <QWidget>
#include <memory>
#include <optional>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_text.h>
#include <string>
#include <vector>
