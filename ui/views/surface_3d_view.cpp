#include "views/surface_3d_view.h"

#include <QFile>
#include <QGuiApplication>
#include <QHash>
#include <QLabel>
#include <QTemporaryDir>
#include <QTextStream>
#include <QTimer>
#include <QVBoxLayout>
#include <QtDataVisualization/Q3DSurface>
#include <QtDataVisualization/QCustom3DItem>
#include <QtDataVisualization/QSurface3DSeries>
#include <QtDataVisualization/QSurfaceDataProxy>
#include <QtDataVisualization/QValue3DAxis>
#include <algorithm>
#include <cmath>
#include <memory>

#include "models/term_colors.h"

namespace stepfis::ui {

bool platformHasOpenGL() {
  if (qEnvironmentVariableIsSet("STEPFIS_NO_GL")) return false;
  const QString p = QGuiApplication::platformName();
  return p != QLatin1String("offscreen") && p != QLatin1String("minimal");
}

namespace {
constexpr int kTexelsPerColour = 8;  // a block per colour, so filtering never mixes two
constexpr double kPointRadius = 0.018;  // of the half box (mesh coordinates span -1 .. 1)

// A block of texels per colour, side by side.
QImage paletteTexture(const QList<QColor>& colours) {
  QImage texture(static_cast<int>(colours.size()) * kTexelsPerColour, kTexelsPerColour, QImage::Format_RGB32);
  for (int c = 0; c < colours.size(); ++c)
    for (int i = 0; i < kTexelsPerColour; ++i)
      for (int j = 0; j < kTexelsPerColour; ++j) texture.setPixelColor(c * kTexelsPerColour + i, j, colours[c]);
  return texture;
}
}  // namespace

struct Surface3DView::Impl {
  Q3DSurface* graph = nullptr;  // owned by the window container
  QSurface3DSeries* series = nullptr;
  QLabel* placeholder = nullptr;
  // The step markers: one custom item (owned by the graph once added).
  std::vector<Surface3DPoint> points;
  QCustom3DItem* pointsItem = nullptr;
  std::unique_ptr<QTemporaryDir> meshDir;
  QStringList meshFiles;  // the newest last; older ones are removed once replaced twice
  int meshSerial = 0;
  int drawn = 0;
  QTimer* rebuild = nullptr;
  bool hasRange = false;
  double xMin = 0, xMax = 1, yMin = 0, yMax = 1, zMin = 0, zMax = 1;
};

Surface3DView::Surface3DView(QWidget* parent) : QWidget(parent), impl_(std::make_unique<Impl>()) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  if (!platformHasOpenGL()) {
    impl_->placeholder = new QLabel(tr("3-D surface not available on this display (no OpenGL).\n"
                                       "The heat map shows the same surface."),
                                    this);
    impl_->placeholder->setAlignment(Qt::AlignCenter);
    impl_->placeholder->setWordWrap(true);
    layout->addWidget(impl_->placeholder);
    return;
  }
  impl_->graph = new Q3DSurface;
  QWidget* container = QWidget::createWindowContainer(impl_->graph, this);  // takes ownership of the window
  container->setMinimumSize(200, 160);
  container->setFocusPolicy(Qt::StrongFocus);
  container->setToolTip(tr("Drag with the right mouse button to rotate, wheel to zoom"));
  layout->addWidget(container);
  impl_->series = new QSurface3DSeries;
  impl_->series->setDrawMode(QSurface3DSeries::DrawSurfaceAndWireframe);
  impl_->series->setFlatShadingEnabled(false);
  QLinearGradient gradient;
  for (int k = 0; k <= 10; ++k) gradient.setColorAt(k / 10.0, scaleColor(k / 10.0));
  impl_->series->setBaseGradient(gradient);
  impl_->series->setColorStyle(Q3DTheme::ColorStyleRangeGradient);
  impl_->graph->addSeries(impl_->series);  // the graph owns the series
  impl_->graph->setAxisX(new QValue3DAxis);
  impl_->graph->setAxisY(new QValue3DAxis);
  impl_->graph->setAxisZ(new QValue3DAxis);
  impl_->graph->activeTheme()->setType(Q3DTheme::ThemeQt);
  impl_->graph->scene()->activeCamera()->setCameraPreset(Q3DCamera::CameraPresetIsometricRight);
  impl_->graph->setHorizontalAspectRatio(1.0);
  impl_->rebuild = new QTimer(this);
  impl_->rebuild->setSingleShot(true);
  impl_->rebuild->setInterval(30);  // coalesces the model changes of a drag
  connect(impl_->rebuild, &QTimer::timeout, this, &Surface3DView::rebuildPoints);
}

Surface3DView::~Surface3DView() = default;

bool Surface3DView::hasGraph() const noexcept { return impl_->graph != nullptr; }

void Surface3DView::setGrid(const SurfaceGrid& grid, const QString& xLabel, const QString& yLabel, const QString& zLabel) {
  if (impl_->graph == nullptr || !grid.valid()) return;
  // Data Visualization: X and Z are the ground plane, Y is up.
  auto* rows = new QSurfaceDataArray;  // handed to the proxy, which owns it
  rows->reserve(grid.n);
  for (int j = 0; j < grid.n; ++j) {  // rows along strength (Z)
    auto* row = new QSurfaceDataRow(grid.n);
    for (int i = 0; i < grid.n; ++i)
      (*row)[i].setPosition(QVector3D(static_cast<float>(grid.x(i)), static_cast<float>(grid.at(i, j)),
                                      static_cast<float>(grid.y(j))));
    rows->append(row);
  }
  impl_->series->dataProxy()->resetArray(rows);
  impl_->graph->axisX()->setTitle(xLabel);
  impl_->graph->axisX()->setTitleVisible(true);
  impl_->graph->axisX()->setRange(static_cast<float>(grid.xMin), static_cast<float>(grid.xMax));
  impl_->graph->axisZ()->setTitle(yLabel);
  impl_->graph->axisZ()->setTitleVisible(true);
  impl_->graph->axisZ()->setRange(static_cast<float>(grid.yMin), static_cast<float>(grid.yMax));
  impl_->graph->axisY()->setTitle(zLabel);
  impl_->graph->axisY()->setTitleVisible(true);
  impl_->graph->axisY()->setRange(static_cast<float>(grid.zMin), static_cast<float>(grid.zMax));
  const bool rangeChanged = !impl_->hasRange || impl_->xMin != grid.xMin || impl_->xMax != grid.xMax ||
                            impl_->yMin != grid.yMin || impl_->yMax != grid.yMax || impl_->zMin != grid.zMin ||
                            impl_->zMax != grid.zMax;
  impl_->hasRange = true;
  impl_->xMin = grid.xMin;
  impl_->xMax = grid.xMax;
  impl_->yMin = grid.yMin;
  impl_->yMax = grid.yMax;
  impl_->zMin = grid.zMin;
  impl_->zMax = grid.zMax;
  if (rangeChanged && !impl_->points.empty()) impl_->rebuild->start();
}

void Surface3DView::setPoints(std::vector<Surface3DPoint> points) {
  impl_->points = std::move(points);
  if (impl_->graph != nullptr) impl_->rebuild->start();
}

const std::vector<Surface3DPoint>& Surface3DView::points() const noexcept { return impl_->points; }

int Surface3DView::drawnPointCount() const noexcept { return impl_->drawn; }

// Points inside the box, in mesh coordinates: -1 .. 1 spans each axis range.
// Data Visualization: X = input 0, Y (up) = output, Z = input 1; its Z
// translation runs against the data, hence the sign.
struct Surface3DView::PlacedPoints {
  struct Placed {
    double x, y, z;
    int colour;
  };
  std::vector<Placed> placed;
  QList<QColor> colours;  // the palette; Placed::colour indexes it
};

void Surface3DView::rebuildPoints() {
  Impl& d = *impl_;
  if (d.graph == nullptr) return;
  if (!d.meshDir) d.meshDir = std::make_unique<QTemporaryDir>();
  const PlacedPoints points = placePoints();
  if (points.placed.empty()) {
    if (d.pointsItem != nullptr) d.pointsItem->setVisible(false);
    d.drawn = 0;
    return;
  }
  const QString file = d.meshDir->filePath(QStringLiteral("steps-%1.obj").arg(++d.meshSerial));
  if (!writePointsMesh(file, points)) return;
  showPointsItem(file, paletteTexture(points.colours));
  d.drawn = static_cast<int>(points.placed.size());
  // The renderer reads the file on its next frame: keep the previous one too.
  d.meshFiles << file;
  while (d.meshFiles.size() > 2) QFile::remove(d.meshFiles.takeFirst());
}

Surface3DView::PlacedPoints Surface3DView::placePoints() const {
  const Impl& d = *impl_;
  PlacedPoints out;
  QHash<QRgb, int> colourIndex;
  const auto norm = [](double v, double lo, double hi) { return hi > lo ? 2.0 * (v - lo) / (hi - lo) - 1.0 : 0.0; };
  for (const Surface3DPoint& p : d.points) {
    if (!d.hasRange || !std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
    if (p.x < d.xMin || p.x > d.xMax || p.y < d.yMin || p.y > d.yMax) continue;
    // Quantised so that the palette texture stays small.
    const QColor q(p.color.red() & 0xF0, p.color.green() & 0xF0, p.color.blue() & 0xF0);
    auto it = colourIndex.find(q.rgb());
    if (it == colourIndex.end()) {
      it = colourIndex.insert(q.rgb(), static_cast<int>(out.colours.size()));
      out.colours.push_back(q);
    }
    out.placed.push_back({norm(p.x, d.xMin, d.xMax), std::clamp(norm(p.z, d.zMin, d.zMax), -1.0, 1.0),
                          -norm(p.y, d.yMin, d.yMax), it.value()});
  }
  return out;
}

// A Wavefront OBJ file with an octahedron per point, its texture coordinate
// picking the point's colour from the palette texture; false if it cannot be written.
bool Surface3DView::writePointsMesh(const QString& file, const PlacedPoints& points) const {
  // The octahedra look round on screen: Y is drawn 1/aspectRatio as long as X and Z.
  const double rx = kPointRadius;
  const double ry = kPointRadius * static_cast<double>(impl_->graph->aspectRatio());
  const double rz = kPointRadius;
  QFile f(file);
  if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate)) return false;
  QTextStream out(&f);
  out.setRealNumberNotation(QTextStream::FixedNotation);
  out.setRealNumberPrecision(5);
  static const int kSigns[8][3] = {{1, 1, 1}, {-1, 1, 1}, {-1, -1, 1}, {1, -1, 1},
                                   {1, 1, -1}, {-1, 1, -1}, {-1, -1, -1}, {1, -1, -1}};
  for (const auto& s : kSigns) out << "vn " << s[0] * 0.57735 << ' ' << s[1] * 0.57735 << ' ' << s[2] * 0.57735 << '\n';
  for (const PlacedPoints::Placed& p : points.placed) {
    out << "v " << p.x + rx << ' ' << p.y << ' ' << p.z << '\n';
    out << "v " << p.x - rx << ' ' << p.y << ' ' << p.z << '\n';
    out << "v " << p.x << ' ' << p.y + ry << ' ' << p.z << '\n';
    out << "v " << p.x << ' ' << p.y - ry << ' ' << p.z << '\n';
    out << "v " << p.x << ' ' << p.y << ' ' << p.z + rz << '\n';
    out << "v " << p.x << ' ' << p.y << ' ' << p.z - rz << '\n';
    out << "vt " << (p.colour + 0.5) / static_cast<double>(points.colours.size()) << " 0.5\n";
  }
  // Vertex order +x -x +y -y +z -z; faces wound outwards, one per octant.
  static const int kFaces[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  for (std::size_t k = 0; k < points.placed.size(); ++k) {
    const std::size_t v0 = 6 * k + 1, t = k + 1;
    for (int face = 0; face < 8; ++face) {
      out << 'f';
      for (int c = 0; c < 3; ++c) out << ' ' << v0 + static_cast<std::size_t>(kFaces[face][c]) << '/' << t << '/' << face + 1;
      out << '\n';
    }
  }
  return true;
}

// The points' custom item, created on first use, showing this mesh and texture over the axis box.
void Surface3DView::showPointsItem(const QString& file, const QImage& texture) {
  Impl& d = *impl_;
  const QVector3D centre(static_cast<float>(0.5 * (d.xMin + d.xMax)), static_cast<float>(0.5 * (d.zMin + d.zMax)),
                         static_cast<float>(0.5 * (d.yMin + d.yMax)));
  const QVector3D span(static_cast<float>(d.xMax - d.xMin), static_cast<float>(d.zMax - d.zMin),
                       static_cast<float>(d.yMax - d.yMin));
  const bool created = d.pointsItem == nullptr;
  if (created) {
    d.pointsItem = new QCustom3DItem;
    d.pointsItem->setPositionAbsolute(false);
    d.pointsItem->setScalingAbsolute(false);  // scaling in data units: the mesh's -1 .. 1 spans the axes
    d.pointsItem->setShadowCasting(false);
  }
  d.pointsItem->setPosition(centre);
  d.pointsItem->setScaling(span);
  d.pointsItem->setTextureImage(texture);
  d.pointsItem->setMeshFile(file);
  d.pointsItem->setVisible(true);
  if (created) {
    d.graph->addCustomItem(d.pointsItem);  // the graph owns it
    // The renderer takes the texture when it first meets the item and then
    // also applies the pending texture change, by then emptied (the points
    // came out black): hand the texture over again once it has drawn a frame.
    QTimer::singleShot(150, this, [this, texture] {
      if (impl_->pointsItem != nullptr) impl_->pointsItem->setTextureImage(texture);
    });
  }
}

QImage Surface3DView::renderImage() const {
  if (impl_->graph == nullptr) return {};
  const QSize s = size() * devicePixelRatioF();
  return impl_->graph->renderToImage(4, s);
}

}  // namespace stepfis::ui
