/* Decode/re-encode any project message by fingerprint with the generated C
 * bindings (used by xb-lcm-send to check them). */
#ifndef XB_TYPES_TABLE_H
#define XB_TYPES_TABLE_H

#define XB_TYPES_UNKNOWN -2
#define XB_TYPES_MISMATCH -1

/* 0 when buf is a message whose decode + encode gives the same bytes. */
int xb_types_roundtrip_check(const void *buf, int len);
#endif
