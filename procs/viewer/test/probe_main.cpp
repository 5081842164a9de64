/* viewer-probe video FILE: what OpenCV reads back from a rendered video:
 * "frames N fps F width W height H" (frames counted by decoding them all). */
#include <cstdio>
#include <cstring>

#include <opencv2/videoio.hpp>

int main(int argc, char **argv)
{
    if (argc != 3 || strcmp(argv[1], "video") != 0) {
        fprintf(stderr, "usage: viewer-probe video FILE\n");
        return 2;
    }
    cv::VideoCapture cap(argv[2], cv::CAP_FFMPEG);
    if (!cap.isOpened()) {
        fprintf(stderr, "viewer-probe: %s: cannot open\n", argv[2]);
        return 1;
    }
    int n = 0, w = 0, h = 0;
    cv::Mat f;
    while (cap.read(f)) {
        n++;
        w = f.cols;
        h = f.rows;
    }
    printf("frames %d fps %.3f width %d height %d\n", n, cap.get(cv::CAP_PROP_FPS), w, h);
    return 0;
}
