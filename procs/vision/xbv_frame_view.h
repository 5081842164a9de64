/* FRAME decoded in place: the fields of an LCM-encoded xb.frame_t are read
 * and `data` points into the encoded buffer instead of into a fresh copy
 * (the generated decoder mallocs and copies every frame: 6.9 MB and its
 * page faults at 1920x1200).  The buffer must outlive the view.  The
 * fingerprint, every length and the announced size are checked; nothing is
 * allocated, so there is no cleanup.  Plain C11 on LCM's coretypes. */
#ifndef XBV_FRAME_VIEW_H
#define XBV_FRAME_VIEW_H
#include "xb_frame_t.h"

#ifdef __cplusplus
extern "C" {
#endif

/* 0, or -1 with what is wrong in why (fingerprint, truncated header, size
 * negative or beyond the buffer).  The pixel layout itself is the
 * pipeline's to check (check_frame). */
int xbv_frame_view(const void *buf, int len, xb_frame_t *f, const char **why);

#ifdef __cplusplus
}
#endif
#endif
