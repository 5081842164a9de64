/* Label parsing, class statistics and the Mahalanobis LUT of teach.hpp. */
#include "teach.hpp"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

namespace xbv {

const char *const kClassNames[7] = {"carpet", "white", "green", "orange", "yellow", "blue", "black"};

int class_from_name(const std::string &name)
{
    for (int i = 0; i < 7; i++)
        if (name == kClassNames[i])
            return i;
    return -1;
}

static bool parse_region(std::istringstream &ls, int cls, Region &r, std::string &why)
{
    std::string shape;
    ls >> shape;
    r.cls = cls;
    std::vector<double> v;
    double x;
    while (ls >> x)
        v.push_back(x);
    if (!ls.eof()) {
        why = "non-numeric coordinate";
        return false;
    }
    if (shape == "rect" && v.size() == 4) {
        int x0 = (int)v[0], y0 = (int)v[1], x1 = (int)v[2], y1 = (int)v[3];
        r.poly = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
    } else if (shape == "circle" && v.size() == 3 && v[2] > 0) {
        cv::ellipse2Poly(cv::Point((int)std::lround(v[0]), (int)std::lround(v[1])),
                         cv::Size((int)std::lround(v[2]), (int)std::lround(v[2])), 0, 0, 360, 10, r.poly);
    } else if (shape == "poly" && v.size() >= 6 && v.size() % 2 == 0) {
        for (size_t i = 0; i < v.size(); i += 2)
            r.poly.emplace_back((int)std::lround(v[i]), (int)std::lround(v[i + 1]));
    } else {
        why = "expected 'rect X0 Y0 X1 Y1', 'circle CX CY R' or 'poly X1 Y1 X2 Y2 X3 Y3 ...'";
        return false;
    }
    return true;
}

bool parse_labels(const std::string &path, std::vector<LabelledImage> &out, std::string &err)
{
    std::ifstream in(path);
    if (!in) {
        err = "cannot open label file '" + path + "'";
        return false;
    }
    std::string dir = path.find('/') == std::string::npos ? "." : path.substr(0, path.rfind('/'));
    std::string line;
    for (int lineno = 1; std::getline(in, line); lineno++) {
        if (line.find('#') != std::string::npos)
            line.resize(line.find('#'));
        std::istringstream ls(line);
        std::string word;
        if (!(ls >> word))
            continue;
        std::string where = path + ":" + std::to_string(lineno) + ": ";
        if (word == "image") {
            std::string p;
            ls >> p;
            if (p.empty()) {
                err = where + "image needs a path";
                return false;
            }
            LabelledImage li;
            li.image_path = p[0] == '/' ? p : dir + "/" + p;
            out.push_back(li);
            continue;
        }
        if (word == "frame") {
            LabelledImage li;
            std::string log;
            if (!(ls >> log >> li.frame_index) || li.frame_index < 0) {
                err = where + "expected 'frame LOG N [CHANNEL]'";
                return false;
            }
            ls >> li.channel;
            li.log_path = log[0] == '/' ? log : dir + "/" + log;
            out.push_back(li);
            continue;
        }
        int cls = class_from_name(word);
        if (cls < 0) {
            err = where + "unknown class '" + word + "'";
            return false;
        }
        if (out.empty()) {
            err = where + "region before any 'image' or 'frame' line";
            return false;
        }
        Region r;
        std::string why;
        if (!parse_region(ls, cls, r, why)) {
            err = where + why;
            return false;
        }
        out.back().regions.push_back(r);
    }
    return true;
}

void Teacher::add(const cv::Mat &rgb, const std::vector<Region> &regions)
{
    CV_Assert(rgb.type() == CV_8UC3);
    for (const Region &r : regions) {
        cv::Mat mask = cv::Mat::zeros(rgb.size(), CV_8U);
        cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{r.poly}, cv::Scalar(255));
        for (int y = 0; y < rgb.rows; y++)
            for (int x = 0; x < rgb.cols; x++)
                if (mask.at<uint8_t>(y, x))
                    samples_[r.cls].push_back(rgb.at<cv::Vec3b>(y, x));
    }
}

std::array<ClassStats, 7> Teacher::stats() const
{
    std::array<ClassStats, 7> st;
    for (int c = 0; c < 7; c++) {
        const auto &s = samples_[c];
        if (s.size() < 4)
            continue;
        cv::Mat data((int)s.size(), 3, CV_64F);
        for (size_t i = 0; i < s.size(); i++)
            for (int k = 0; k < 3; k++)
                data.at<double>((int)i, k) = s[i][k];
        cv::Mat cov, mean;
        cv::calcCovarMatrix(data, cov, mean, cv::COVAR_NORMAL | cv::COVAR_ROWS | cv::COVAR_SCALE, CV_64F);
        /* Regularise: quantisation and unseen lighting spread every class a little. */
        cov += cv::Mat::eye(3, 3, CV_64F) * 4.0;
        st[c].count = (long)s.size();
        st[c].mean = cv::Vec3d(mean.at<double>(0), mean.at<double>(1), mean.at<double>(2));
        cv::Mat inv = cov.inv(cv::DECOMP_SVD);
        st[c].inv_cov = cv::Matx33d(inv.ptr<double>());
    }
    return st;
}

void build_lut(const std::array<ClassStats, 7> &stats, double threshold, xbv_lut_t *lut)
{
    for (size_t i = 0; i < lut->size; i++) {
        double rgb[3];
        xbv_lut_cell_rgb(lut, i, rgb);
        cv::Vec3d x(rgb[0], rgb[1], rgb[2]);
        double best = std::numeric_limits<double>::infinity();
        int arg = -1;
        for (int c = 0; c < 7; c++) {
            if (!stats[c].count)
                continue;
            cv::Vec3d d = x - stats[c].mean;
            double m = std::sqrt(d.dot(stats[c].inv_cov * d)); /* eq. 4.1 */
            if (m < best) {
                best = m;
                arg = c;
            }
        }
        lut->table[i] = (arg >= 0 && best <= threshold) ? (uint8_t)arg : XBV_LUT_NONE;
    }
}

bool save_stats(const std::string &path, const std::array<ClassStats, 7> &stats, double threshold, std::string &err)
{
    try {
        cv::FileStorage fs(path, cv::FileStorage::WRITE);
        if (!fs.isOpened()) {
            err = "cannot write class statistics '" + path + "'";
            return false;
        }
        fs << "mahalanobis_threshold" << threshold << "classes" << "[";
        for (int c = 0; c < 7; c++)
            fs << "{" << "name" << kClassNames[c] << "count" << (int)stats[c].count << "mean" << cv::Mat(stats[c].mean)
               << "inv_cov" << cv::Mat(stats[c].inv_cov) << "}";
        fs << "]";
    } catch (const cv::Exception &e) {
        err = "cannot write class statistics '" + path + "': " + e.what();
        return false;
    }
    return true;
}

std::array<std::array<long, 8>, 7> confusion(const Teacher &t, const xbv_lut_t *lut)
{
    std::array<std::array<long, 8>, 7> m{};
    for (int c = 0; c < 7; c++)
        for (const cv::Vec3b &p : t.samples(c)) {
            uint8_t k = lut->table[xbv_lut_index(lut, p[0], p[1], p[2])];
            m[c][k == XBV_LUT_NONE ? 7 : k]++;
        }
    return m;
}

} // namespace xbv
