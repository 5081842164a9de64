/* Colour spaces, class statistics, the Mahalanobis LUT and the YAML file of colour_model.hpp. */
#include "colour_model.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <vector>

#include "teach.hpp"

namespace xbv {

static constexpr double kChromaOffset = 10.0; /* keeps the logs of dark, noisy pixels tame */

const char *space_name(Space s) { return s == Space::RGB ? "rgb" : "chroma"; }

bool space_from_name(const std::string &name, Space *s)
{
    if (name == "rgb")
        *s = Space::RGB;
    else if (name == "chroma")
        *s = Space::CHROMA;
    else
        return false;
    return true;
}

ModelParams default_params(Space s)
{
    ModelParams p;
    p.space = s;
    if (s == Space::RGB) {
        p.threshold = 6.0;
        p.floor = 2.0;
        p.brightness_floor = 0;
    }
    return p;
}

cv::Vec3d to_space(Space s, double r, double g, double b)
{
    if (s == Space::RGB)
        return {r, g, b};
    double lr = std::log(r + kChromaOffset), lg = std::log(g + kChromaOffset), lb = std::log(b + kChromaOffset);
    /* summed in the order build_lut sums its per-channel parts, so both give the same bits */
    return {lr / 3 + lg / 3 + lb / 3, lr - lg, lb - lg};
}

void ClassAccum::add(const cv::Vec3d &x, double w)
{
    n += w;
    sum += w * x;
    sxx += w * (x * x.t());
}

void ClassAccum::merge(const ClassAccum &o, double f)
{
    n += f * o.n;
    sum += f * o.sum;
    sxx += f * o.sxx;
}

void ClassAccum::scale(double f)
{
    n *= f;
    sum *= f;
    sxx *= f;
}

void ColourModel::set_params(const ModelParams &p)
{
    params_ = p;
    update();
}

void ColourModel::add_rgb(int c, double r, double g, double b, double w)
{
    acc_[c].add(to_space(params_.space, r, g, b), w);
}

/* cov with every spread raised to at least its floor: in the axes scaled by
 * the floors the eigenvalues are clamped to >= 1, so a class keeps the
 * shape its samples give wherever they spread more than the floor. */
static cv::Matx33d floored(const cv::Matx33d &cov, const cv::Vec3d &floor)
{
    cv::Matx33d s = cov;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            s(i, j) /= floor[i] * floor[j];
    cv::Mat evals, evecs;
    cv::eigen(cv::Mat(s), evals, evecs);
    cv::Matx33d V(evecs.ptr<double>()), L = cv::Matx33d::zeros();
    for (int i = 0; i < 3; i++)
        L(i, i) = std::max(evals.at<double>(i), 1.0);
    cv::Matx33d out = V.t() * L * V; /* cv::eigen gives the eigenvectors as rows */
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            out(i, j) *= floor[i] * floor[j];
    return out;
}

void ColourModel::update()
{
    cv::Vec3d floor = cv::Vec3d::all(std::max(params_.floor, 1e-6));
    if (params_.space == Space::CHROMA)
        floor[0] = std::max(params_.brightness_floor, 1e-6);
    for (int c = 0; c < 7; c++) {
        const ClassAccum &a = acc_[c];
        ClassModel &m = cls_[c];
        m = ClassModel{};
        /* A handful of pixels says little about a class; too few is no class at all. */
        if (!(a.n >= 4))
            continue;
        m.n = a.n;
        m.mean = a.sum / a.n;
        m.cov = a.sxx * (1.0 / a.n) - m.mean * m.mean.t();
        m.inv = floored(m.cov, floor).inv(cv::DECOMP_SVD);
    }
}

/* Squared Mahalanobis distance (eq. 4.1) of x, a colour already in the model's space. */
static double mahalanobis2(const ClassModel &m, const cv::Vec3d &x)
{
    if (!(m.n > 0))
        return std::numeric_limits<double>::infinity();
    const cv::Matx33d &k = m.inv;
    double u = x[0] - m.mean[0], v = x[1] - m.mean[1], w = x[2] - m.mean[2];
    double q = k(0, 0) * u * u + k(1, 1) * v * v + k(2, 2) * w * w + 2 * (k(0, 1) * u * v + k(0, 2) * u * w + k(1, 2) * v * w);
    return q > 0 ? q : 0;
}

double ColourModel::distance(int c, double r, double g, double b) const
{
    return std::sqrt(mahalanobis2(cls_[c], to_space(params_.space, r, g, b)));
}

/* The class of minimum distance and its squared distance (infinity if no class). */
static int nearest(const std::array<ClassModel, 7> &cls, const cv::Vec3d &x, double *d2)
{
    double best = std::numeric_limits<double>::infinity();
    int arg = -1;
    for (int c = 0; c < 7; c++) {
        double d = mahalanobis2(cls[c], x);
        if (d < best) {
            best = d;
            arg = c;
        }
    }
    *d2 = best;
    return arg;
}

int ColourModel::classify(double r, double g, double b, double *dist) const
{
    double d2;
    int c = nearest(cls_, to_space(params_.space, r, g, b), &d2);
    if (dist)
        *dist = std::sqrt(d2);
    return d2 <= params_.threshold * params_.threshold ? c : -1;
}

void ColourModel::build_lut(xbv_lut_t *lut) const
{
    /* Every cell centre takes one of 2^bits values per channel: their parts of the coordinates in
     * the space (the logs of chroma) are worked out once per value, not per cell. */
    const int n = 1 << lut->bits;
    std::vector<cv::Vec3d> axis_r(n), axis_g(n), axis_b(n);
    for (int i = 0; i < n; i++) {
        double rgb[3];
        xbv_lut_cell_rgb(lut, ((size_t)i << (2 * lut->bits)) | ((size_t)i << lut->bits) | (size_t)i, rgb);
        double v = rgb[0]; /* the same centre in every channel */
        if (params_.space == Space::RGB) {
            axis_r[i] = {v, 0, 0};
            axis_g[i] = {0, v, 0};
            axis_b[i] = {0, 0, v};
        } else { /* Y = (lr + lg + lb) / 3, u = lr - lg, v = lb - lg */
            double l = std::log(v + kChromaOffset);
            axis_r[i] = {l / 3, l, 0};
            axis_g[i] = {l / 3, -l, -l};
            axis_b[i] = {l / 3, 0, l};
        }
    }
    const double t2 = params_.threshold * params_.threshold;
    size_t i = 0;
    for (int r = 0; r < n; r++)
        for (int g = 0; g < n; g++) {
            cv::Vec3d rg = axis_r[r] + axis_g[g];
            for (int b = 0; b < n; b++, i++) {
                double d2;
                int c = nearest(cls_, rg + axis_b[b], &d2);
                lut->table[i] = c >= 0 && d2 <= t2 ? (uint8_t)c : XBV_LUT_NONE;
            }
        }
}

bool ColourModel::save(const std::string &path, std::string &err) const
{
    try {
        cv::FileStorage fs(path, cv::FileStorage::WRITE);
        if (!fs.isOpened()) {
            err = "cannot write class statistics '" + path + "'";
            return false;
        }
        fs << "space" << space_name(params_.space) << "threshold" << params_.threshold << "floor" << params_.floor
           << "brightness_floor" << params_.brightness_floor << "classes" << "[";
        for (int c = 0; c < 7; c++)
            fs << "{" << "name" << kClassNames[c] << "weight" << acc_[c].n << "mean" << cv::Mat(cls_[c].mean) << "cov"
               << cv::Mat(cls_[c].cov) << "sum" << cv::Mat(acc_[c].sum) << "sxx" << cv::Mat(acc_[c].sxx) << "}";
        fs << "]";
    } catch (const cv::Exception &e) {
        err = "cannot write class statistics '" + path + "': " + e.err;
        return false;
    }
    return true;
}

/* An OpenCV exception's message on one line (it ends in a newline and may hold more). */
static std::string one_line(const cv::Exception &e)
{
    std::string m = e.err.empty() ? e.what() : e.err;
    for (char &c : m)
        if (c == '\n' || c == '\r')
            c = ' ';
    while (!m.empty() && m.back() == ' ')
        m.pop_back();
    return m;
}

static bool finite_mat(const cv::Mat &m, int rows, int cols)
{
    if (m.rows != rows || m.cols != cols || m.type() != CV_64F)
        return false;
    for (int i = 0; i < rows; i++)
        for (int j = 0; j < cols; j++)
            if (!std::isfinite(m.at<double>(i, j)))
                return false;
    return true;
}

bool ColourModel::load(const std::string &path, std::string &err)
{
    std::string where = "class statistics '" + path + "': ";
    if (!std::ifstream(path)) { /* before OpenCV, which would log a line of its own */
        err = "cannot open class statistics '" + path + "'";
        return false;
    }
    try {
        cv::FileStorage fs(path, cv::FileStorage::READ);
        if (!fs.isOpened()) {
            err = "cannot open class statistics '" + path + "'";
            return false;
        }
        ModelParams p;
        std::string space;
        fs["space"] >> space;
        if (!space_from_name(space, &p.space)) {
            err = where + "space '" + space + "', expected rgb or chroma";
            return false;
        }
        fs["threshold"] >> p.threshold;
        fs["floor"] >> p.floor;
        fs["brightness_floor"] >> p.brightness_floor;
        if (!(p.threshold > 0 && p.threshold < 1e3) || !(p.floor >= 0 && p.floor < 1e3) ||
            !(p.brightness_floor >= 0 && p.brightness_floor < 1e3)) {
            err = where + "threshold and floors must be finite, threshold > 0";
            return false;
        }
        cv::FileNode classes = fs["classes"];
        if (!classes.isSeq() || classes.size() != 7) {
            err = where + "expected a list of the 7 classes";
            return false;
        }
        std::array<ClassAccum, 7> acc;
        for (int c = 0; c < 7; c++) {
            cv::FileNode n = classes[c];
            std::string name;
            n["name"] >> name;
            if (name != kClassNames[c]) {
                err = where + "class " + std::to_string(c) + " is '" + name + "', expected '" + kClassNames[c] + "'";
                return false;
            }
            cv::Mat sum, sxx;
            n["weight"] >> acc[c].n;
            n["sum"] >> sum;
            n["sxx"] >> sxx;
            if (!(acc[c].n >= 0 && acc[c].n < 1e15) || !finite_mat(sum, 3, 1) || !finite_mat(sxx, 3, 3)) {
                err = where + "class " + name + ": weight, sum (3x1) and sxx (3x3) must be finite, weight >= 0";
                return false;
            }
            acc[c].sum = cv::Vec3d(sum.ptr<double>());
            acc[c].sxx = cv::Matx33d(sxx.ptr<double>());
        }
        params_ = p;
        acc_ = acc;
    } catch (const cv::Exception &e) {
        err = where + "not a statistics file (" + one_line(e) + ")";
        return false;
    }
    update();
    return true;
}

} // namespace xbv
