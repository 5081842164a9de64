/* Label parsing and sample collection of teach.hpp. */
#include "teach.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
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

static std::vector<cv::Point> disc_poly(double cx, double cy, int radius)
{
    std::vector<cv::Point> poly;
    cv::ellipse2Poly(cv::Point((int)std::lround(cx), (int)std::lround(cy)), cv::Size(radius, radius), 0, 0, 360, 10,
                     poly);
    return poly;
}

/* The regions of one label line after its class name. */
static bool parse_regions(std::istringstream &ls, int cls, std::vector<Region> &out, std::string &why)
{
    std::string shape;
    ls >> shape;
    std::vector<double> v;
    double x;
    while (ls >> x) {
        if (!(std::fabs(x) <= 1e5)) {
            why = "coordinate out of range";
            return false;
        }
        v.push_back(x);
    }
    if (!ls.eof()) {
        why = "non-numeric coordinate";
        return false;
    }
    Region r;
    r.cls = cls;
    if (shape == "rect" && v.size() == 4) {
        int x0 = (int)v[0], y0 = (int)v[1], x1 = (int)v[2], y1 = (int)v[3];
        r.poly = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
    } else if (shape == "circle" && v.size() == 3 && v[2] >= 1) {
        r.poly = disc_poly(v[0], v[1], (int)std::lround(v[2]));
    } else if (shape == "point" && v.size() >= 2 && v.size() % 2 == 0) {
        for (size_t i = 0; i + 2 < v.size(); i += 2)
            out.push_back(Region{cls, disc_poly(v[i], v[i + 1], kPointRadius)});
        r.poly = disc_poly(v[v.size() - 2], v.back(), kPointRadius);
    } else if (shape == "poly" && v.size() >= 6 && v.size() % 2 == 0) {
        for (size_t i = 0; i < v.size(); i += 2)
            r.poly.emplace_back((int)std::lround(v[i]), (int)std::lround(v[i + 1]));
    } else {
        why = "expected 'rect X0 Y0 X1 Y1', 'circle CX CY R', 'point X Y [X Y ...]' or 'poly X1 Y1 X2 Y2 X3 Y3 ...'";
        return false;
    }
    out.push_back(r);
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
        std::string why;
        if (!parse_regions(ls, cls, out.back().regions, why)) {
            err = where + why;
            return false;
        }
    }
    return true;
}

void Teacher::add(const cv::Mat &rgb, const std::vector<Region> &regions)
{
    CV_Assert(rgb.type() == CV_8UC3);
    for (const Region &r : regions) {
        /* Only the region's bounding box, clipped to the image, is looked at. */
        cv::Rect box = cv::boundingRect(r.poly) & cv::Rect(0, 0, rgb.cols, rgb.rows);
        if (box.empty())
            continue;
        cv::Mat mask = cv::Mat::zeros(box.size(), CV_8U);
        std::vector<cv::Point> local;
        for (const cv::Point &p : r.poly)
            local.push_back(p - box.tl());
        cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{local}, cv::Scalar(255));
        for (int y = 0; y < box.height; y++)
            for (int x = 0; x < box.width; x++)
                if (mask.at<uint8_t>(y, x))
                    samples_[r.cls].push_back(rgb.at<cv::Vec3b>(box.y + y, box.x + x));
    }
}

/* The samples of one class that lie within 3 robust spreads (median and
 * MAD per axis of the space, each at least its floor) of the median: a
 * click on a small marker or ball also takes pixels mixed with what
 * surrounds it, and a few of those would stretch the class toward it. */
static std::vector<cv::Vec3d> trimmed(const std::vector<cv::Vec3b> &px, const ModelParams &p)
{
    std::vector<cv::Vec3d> x;
    for (const cv::Vec3b &s : px)
        x.push_back(to_space(p.space, s[0], s[1], s[2]));
    if (x.size() < 4)
        return x;
    cv::Vec3d med, spread;
    for (int k = 0; k < 3; k++) {
        std::vector<double> v, dev;
        for (const cv::Vec3d &a : x)
            v.push_back(a[k]);
        std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
        med[k] = v[v.size() / 2];
        for (double a : v)
            dev.push_back(std::fabs(a - med[k]));
        std::nth_element(dev.begin(), dev.begin() + dev.size() / 2, dev.end());
        double floor = (p.space == Space::CHROMA && k == 0) ? p.brightness_floor : p.floor;
        spread[k] = std::max(1.4826 * dev[dev.size() / 2], floor);
    }
    std::vector<cv::Vec3d> kept;
    for (const cv::Vec3d &a : x) {
        bool in = true;
        for (int k = 0; k < 3; k++)
            in = in && std::fabs(a[k] - med[k]) <= 3 * spread[k];
        if (in)
            kept.push_back(a);
    }
    return kept;
}

ColourModel Teacher::model(const ModelParams &p) const
{
    ColourModel m(p);
    for (int c = 0; c < 7; c++)
        for (const cv::Vec3d &x : trimmed(samples_[c], p))
            m.accum()[c].add(x);
    m.update();
    return m;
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
