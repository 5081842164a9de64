/* Packet codec, CRC and framing: the vectors of docs/protocol.md, exhaustive
 * single-bit flips, a long stream with garbage and truncations, and the
 * codec's refusals. */
#include <check.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "protocol_vectors.h"
#include "xb_crc16.h"
#include "xb_packet.h"
#include "xb_protocol.h"
#include "xb_check.h"

#define DOC_PATH XB_SOURCE_CONFIG_DIR "/../docs/protocol.md"

typedef struct {
    char name[1024];
    uint8_t bytes[XB_MAX_PARTS][XB_PACKET_LEN];
    int parts;
} doc_vector_t;

static int parse_hex_packet(const char *s, uint8_t out[XB_PACKET_LEN])
{
    for (int i = 0; i < XB_PACKET_LEN; i++) {
        unsigned v;
        if (sscanf(s + 2 * i, "%2x", &v) != 1)
            return -1;
        out[i] = (uint8_t)v;
    }
    return 0;
}

/* Rows "| `name` | `HEX HEX ...` |" after the "## Test vectors" heading. */
static int read_doc_vectors(doc_vector_t *v, int max)
{
    FILE *f = fopen(DOC_PATH, "r");
    ck_assert_msg(f != NULL, "cannot open %s", DOC_PATH);
    char line[1024];
    int n = 0, in_section = 0;
    while (fgets(line, sizeof line, f) && n < max) {
        if (!strncmp(line, "## ", 3))
            in_section = !strncmp(line, "## Test vectors", 15);
        if (!in_section || strncmp(line, "| `", 3) != 0)
            continue;
        char *name = line + 3, *end = strchr(name, '`');
        char *hex = end ? strstr(end + 1, "`") : NULL;
        ck_assert_ptr_nonnull(hex);
        *end = 0;
        snprintf(v[n].name, sizeof v[n].name, "%s", name);
        hex++;
        v[n].parts = 0;
        while (*hex && *hex != '`') {
            ck_assert_int_lt(v[n].parts, XB_MAX_PARTS);
            ck_assert_int_eq(parse_hex_packet(hex, v[n].bytes[v[n].parts]), 0);
            v[n].parts++;
            hex += 2 * XB_PACKET_LEN;
            while (*hex == ' ')
                hex++;
        }
        n++;
    }
    fclose(f);
    return n;
}

static const protocol_vector_t *find_vector(const char *name)
{
    for (size_t i = 0; i < NUM_PROTOCOL_VECTORS; i++)
        if (!strcmp(protocol_vectors[i].name, name))
            return &protocol_vectors[i];
    return NULL;
}

START_TEST(crc_check_value)
{
    ck_assert_uint_eq(xb_crc16((const uint8_t *)"123456789", 9), 0x29B1);
    ck_assert_uint_eq(xb_crc16((const uint8_t *)"", 0), 0xFFFF);
}
END_TEST

/* Encode reproduces the documented bytes exactly. */
START_TEST(doc_vectors_encode)
{
    doc_vector_t v[32];
    int n = read_doc_vectors(v, 32);
    ck_assert_int_eq(n, (int)NUM_PROTOCOL_VECTORS);
    for (int i = 0; i < n; i++) {
        const protocol_vector_t *pv = find_vector(v[i].name);
        ck_assert_msg(pv != NULL, "vector %s not in protocol_vectors.h", v[i].name);
        xb_packet_t p[XB_MAX_PARTS];
        int parts = xb_encode(&pv->msg, pv->tag, p);
        ck_assert_int_eq(parts, v[i].parts);
        for (int k = 0; k < parts; k++) {
            uint8_t wire[XB_PACKET_LEN];
            xb_packet_pack(&p[k], wire);
            ck_assert_msg(!memcmp(wire, v[i].bytes[k], XB_PACKET_LEN), "vector %s part %d differs", v[i].name, k);
        }
    }
}
END_TEST

static void assert_msg_equal(const char *name, const xb_msg_t *a, const xb_msg_t *b)
{
    ck_assert_msg(a->code == b->code && a->dst == b->dst && a->src == b->src && a->want_ack == b->want_ack,
                  "%s: header differs", name);
    /* Compare the decoded values field by field at wire resolution. */
    xb_packet_t pa[XB_MAX_PARTS], pb[XB_MAX_PARTS];
    int na = xb_encode(a, 0, pa), nb = xb_encode(b, 0, pb);
    ck_assert_int_eq(na, nb);
    ck_assert_msg(!memcmp(pa, pb, sizeof pa[0] * (size_t)na), "%s: values differ", name);
}

/* Decode of the documented bytes gives back the messages. */
START_TEST(doc_vectors_decode)
{
    doc_vector_t v[32];
    int n = read_doc_vectors(v, 32);
    for (int i = 0; i < n; i++) {
        const protocol_vector_t *pv = find_vector(v[i].name);
        xb_assembler_t a;
        xb_assembler_init(&a);
        xb_msg_t m;
        memset(&m, 0, sizeof m);
        int rc = 0;
        for (int k = 0; k < v[i].parts; k++) {
            xb_packet_t p;
            ck_assert_int_eq(xb_packet_unpack(v[i].bytes[k], &p), XB_OK);
            rc = xb_decode(&a, &p, &m);
            ck_assert_int_eq(rc, k == v[i].parts - 1 ? 1 : 0);
        }
        assert_msg_equal(v[i].name, &m, &pv->msg);
    }
}
END_TEST

/* Spot values decoded, independent of the encoder. */
START_TEST(decoded_values)
{
    const uint8_t body[12] = {0x03, 0xF0, 0x84, 0x00, 0xDC, 0x05, 0x06, 0xFF, 0xB8, 0x0B, 0xF4, 0x46};
    xb_packet_t p;
    xb_msg_t m;
    xb_assembler_t a;
    xb_assembler_init(&a);
    ck_assert_int_eq(xb_packet_unpack(body, &p), XB_OK);
    ck_assert_int_eq(xb_decode(&a, &p, &m), 1);
    ck_assert_int_eq(m.code, XB_CMD_BODY_VELOCITY);
    ck_assert(m.want_ack);
    ck_assert_float_eq_tol(m.u.vel.vx, 1.5f, 1e-6f);
    ck_assert_float_eq_tol(m.u.vel.vy, -0.25f, 1e-6f);
    ck_assert_float_eq_tol(m.u.vel.omega, 3.0f, 1e-6f);
    ck_assert_int_eq(xb_addr_team(m.dst), 0);
    ck_assert_int_eq(xb_addr_id(m.dst), 3);
}
END_TEST

START_TEST(every_single_bit_flip_rejected)
{
    doc_vector_t v[32];
    int n = read_doc_vectors(v, 32), flips = 0;
    for (int i = 0; i < n; i++)
        for (int k = 0; k < v[i].parts; k++)
            for (int byte = 0; byte < XB_PACKET_LEN; byte++)
                for (int bit = 0; bit < 8; bit++) {
                    uint8_t w[XB_PACKET_LEN];
                    memcpy(w, v[i].bytes[k], sizeof w);
                    w[byte] ^= (uint8_t)(1u << bit);
                    xb_packet_t p;
                    ck_assert_int_ne(xb_packet_unpack(w, &p), XB_OK);
                    flips++;
                }
    ck_assert_int_eq(flips, 20 * 12 * 8 + 0 * n); /* 20 packets in the vectors */
}
END_TEST

/* xorshift: deterministic, independent of libc's rand(). */
static uint32_t rng_next(uint32_t *s)
{
    *s ^= *s << 13;
    *s ^= *s >> 17;
    *s ^= *s << 5;
    return *s;
}

static xb_packet_t random_packet(uint32_t *s, uint32_t serial)
{
    xb_packet_t p = {.dst = (uint8_t)(rng_next(s) % 32), .src = XB_ADDR_MASTER,
                     .cmd = (uint8_t)(rng_next(s) % (XB_CMD_LAST_MASTER + 1))};
    /* The serial number in the data makes every sent packet unique. */
    memcpy(p.data, &serial, 4);
    p.data[4] = (uint8_t)rng_next(s);
    p.data[5] = (uint8_t)rng_next(s);
    p.param = (uint8_t)rng_next(s);
    return p;
}

START_TEST(stream_with_garbage_and_truncations)
{
    enum { N = 100000 };
    uint8_t *stream = malloc((size_t)N * 40);
    uint8_t *intact = calloc(N, 1), *got = calloc(N, 1);
    xb_packet_t *sent = malloc(sizeof *sent * N);
    size_t len = 0;
    uint32_t s = 0x12345678u;
    int n_intact = 0, recovered = 0, foreign = 0;
    for (uint32_t i = 0; i < N; i++) {
        uint8_t f[XB_FRAME_LEN];
        sent[i] = random_packet(&s, i);
        xb_frame_packet(&sent[i], f);
        size_t take = XB_FRAME_LEN;
        if (rng_next(&s) % 100 < 10)
            take = 1 + rng_next(&s) % (XB_FRAME_LEN - 1); /* truncated */
        memcpy(stream + len, f, take);
        len += take;
        intact[i] = take == XB_FRAME_LEN;
        n_intact += intact[i];
        if (rng_next(&s) % 100 < 30) { /* garbage burst, sync bytes included */
            size_t g = rng_next(&s) % 20;
            for (size_t k = 0; k < g; k++)
                stream[len++] = (rng_next(&s) % 8 == 0) ? XB_SYNC : (uint8_t)rng_next(&s);
        }
    }
    xb_deframer_t d;
    xb_deframer_init(&d);
    for (size_t i = 0; i < len; i++) {
        xb_packet_t p;
        if (!xb_deframer_push(&d, stream[i], &p))
            continue;
        uint32_t serial;
        memcpy(&serial, p.data, 4);
        if (serial < N && !memcmp(&p, &sent[serial], sizeof p)) {
            if (!got[serial])
                recovered += intact[serial];
            got[serial] = 1;
        } else {
            foreign++;
        }
    }
    for (uint32_t i = 0; i < N; i++)
        if (intact[i] && !got[i])
            printf("lost intact packet %u\n", i);
    printf("stream: %zu bytes, %d intact packets, %d recovered, %d false accepts, %u rejected candidates\n",
           len, n_intact, recovered, foreign, d.rejected);
    ck_assert_int_eq(foreign, 0);
    ck_assert_int_eq(recovered, n_intact);
    free(stream);
    free(intact);
    free(got);
    free(sent);
}
END_TEST

START_TEST(encoder_refuses_out_of_range)
{
    xb_packet_t p[XB_MAX_PARTS];
    xb_msg_t m = {.code = XB_CMD_BODY_VELOCITY, .dst = 3, .src = XB_ADDR_MASTER, .u.vel = {40.0f, 0, 0}};
    ck_assert_int_eq(xb_encode(&m, 0, p), XB_ERR_RANGE);
    m.u.vel.vx = 0.0f / 0.0f;
    ck_assert_int_eq(xb_encode(&m, 0, p), XB_ERR_RANGE);
    xb_msg_t t = {.code = XB_CMD_TRACK, .dst = 3, .src = XB_ADDR_MASTER, .u.track = {.kind = 9}};
    ck_assert_int_eq(xb_encode(&t, 0, p), XB_ERR_PARAM);
    xb_msg_t wrong_src = {.code = XB_CMD_STOP, .dst = 3, .src = 5};
    ck_assert_int_eq(xb_encode(&wrong_src, 0, p), XB_ERR_ADDR);
    xb_msg_t l = {.code = XB_CMD_LISSAJOUS, .dst = 3, .src = XB_ADDR_MASTER, .u.liss = {.dur_x = 0, .dur_y = 10}};
    ck_assert_int_eq(xb_encode(&l, 0, p), XB_ERR_RANGE);
}
END_TEST

START_TEST(multipart_out_of_order_discarded)
{
    const protocol_vector_t *pv = find_vector("lissajous-circle");
    xb_packet_t p[XB_MAX_PARTS], q[XB_MAX_PARTS];
    ck_assert_int_eq(xb_encode(&pv->msg, 1, p), 4);
    ck_assert_int_eq(xb_encode(&pv->msg, 2, q), 4);
    xb_assembler_t a;
    xb_assembler_init(&a);
    xb_msg_t m;
    ck_assert_int_eq(xb_decode(&a, &p[0], &m), 0);
    ck_assert_int_eq(xb_decode(&a, &p[2], &m), XB_ERR_PART); /* part 1 lost */
    ck_assert_int_eq(xb_decode(&a, &p[3], &m), XB_ERR_PART);
    /* parts of two figures (different tags) never combine */
    ck_assert_int_eq(xb_decode(&a, &p[0], &m), 0);
    ck_assert_int_eq(xb_decode(&a, &p[1], &m), 0);
    ck_assert_int_eq(xb_decode(&a, &q[2], &m), XB_ERR_PART);
    /* a clean sequence completes */
    for (int k = 0; k < 4; k++)
        ck_assert_int_eq(xb_decode(&a, &q[k], &m), k == 3 ? 1 : 0);
    ck_assert_int_eq(m.u.liss.dur_x, 200);
    ck_assert_float_eq_tol(m.u.liss.amp_y, 0.5f, 1e-6f);
}
END_TEST

START_TEST(random_round_trip)
{
    uint32_t s = 99;
    for (int i = 0; i < 20000; i++) {
        xb_msg_t m = {.code = XB_CMD_LOCAL_POSITION, .dst = (uint8_t)(rng_next(&s) % 32), .src = XB_ADDR_MASTER};
        m.u.pos.dx = (float)((int)(rng_next(&s) % 60001) - 30000) / 1000.0f;
        m.u.pos.dy = (float)((int)(rng_next(&s) % 60001) - 30000) / 1000.0f;
        m.u.pos.dphi = (float)((int)(rng_next(&s) % 62831) - 31415) / 10000.0f;
        xb_packet_t p[XB_MAX_PARTS];
        ck_assert_int_eq(xb_encode(&m, 0, p), 1);
        uint8_t f[XB_FRAME_LEN];
        xb_frame_packet(&p[0], f);
        xb_deframer_t d;
        xb_deframer_init(&d);
        xb_packet_t r;
        int got = 0;
        for (int k = 0; k < XB_FRAME_LEN; k++)
            got += xb_deframer_push(&d, f[k], &r);
        ck_assert_int_eq(got, 1);
        xb_assembler_t a;
        xb_assembler_init(&a);
        xb_msg_t out;
        ck_assert_int_eq(xb_decode(&a, &r, &out), 1);
        ck_assert_float_eq_tol(out.u.pos.dx, m.u.pos.dx, 0.0005f);
        ck_assert_float_eq_tol(out.u.pos.dy, m.u.pos.dy, 0.0005f);
        ck_assert_float_eq_tol(out.u.pos.dphi, m.u.pos.dphi, 0.00005f);
    }
}
END_TEST

int main(void)
{
    Suite *s = suite_create("protocol");
    TCase *tc = tcase_create("core");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, crc_check_value);
    tcase_add_test(tc, doc_vectors_encode);
    tcase_add_test(tc, doc_vectors_decode);
    tcase_add_test(tc, decoded_values);
    tcase_add_test(tc, every_single_bit_flip_rejected);
    tcase_add_test(tc, stream_with_garbage_and_truncations);
    tcase_add_test(tc, encoder_refuses_out_of_range);
    tcase_add_test(tc, multipart_out_of_order_discarded);
    tcase_add_test(tc, random_round_trip);
    suite_add_tcase(s, tc);
    return xb_check_run(s);
}
