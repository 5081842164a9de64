/* Colour spaces, class statistics, the Mahalanobis LUT and the YAML file of colour_model.hpp. */
#include "colour_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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
    return {(lr + lg + lb) / 3.0, lr - lg, lb - lg};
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

double ColourModel::distance(int c, double r, double g, double b) const
{
    const ClassModel &m = cls_[c];
    if (!(m.n > 0))
        return std::numeric_limits<double>::infinity();
    cv::Vec3d d = to_space(params_.space, r, g, b) - m.mean;
    double q = d.dot(m.inv * d);
    return std::sqrt(q > 0 ? q : 0); /* eq. 4.1 */
}

int ColourModel::classify(double r, double g, double b, double *dist) const
{
    double best = std::numeric_limits<double>::infinity();
    int arg = -1;
    for (int c = 0; c < 7; c++) {
        double d = distance(c, r, g, b);
        if (d < best) {
            best = d;
            arg = c;
        }
    }
    if (dist)
        *dist = best;
    return best <= params_.threshold ? arg : -1;
}

void ColourModel::build_lut(xbv_lut_t *lut) const
{
    for (size_t i = 0; i < lut->size; i++) {
        double rgb[3];
        xbv_lut_cell_rgb(lut, i, rgb);
        int c = classify(rgb[0], rgb[1], rgb[2]);
        lut->table[i] = c >= 0 ? (uint8_t)c : XBV_LUT_NONE;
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
        err = "cannot write class statistics '" + path + "': " + e.what();
        return false;
    }
    return true;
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
        err = where + e.what();
        return false;
    }
    update();
    return true;
}

} // namespace xbv
