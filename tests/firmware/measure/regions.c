/*
 * A QEMU TCG plugin that counts the guest's instructions and notes the
 * count each time the guest executes the instruction at one address (the
 * firmware's `kinematics_mark`), so that a region between two marks costs
 * the difference. Built against QEMU's plugin API, version 1 (QEMU 7.2, as
 * Debian ships it, without the plugin header): the few declarations it
 * needs are written out below, as that API defines them.
 *
 * Usage: -plugin ./libregions.so,mark=0x08000abc[,profile=FILE]
 * Prints, when the guest exits: "regions: marks N" and one count a line.
 * With profile=FILE, also writes each translated block's address, its
 * instructions and how many times it ran inside the regions (between an
 * odd and the next even mark), one block a line, for a profile by
 * function (the script maps addresses to symbols).
 */
#include <inttypes.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* --- QEMU plugin API, version 1 (qemu-plugin.h) --- */
typedef uint64_t qemu_plugin_id_t;
struct qemu_plugin_tb;
struct qemu_plugin_insn;
enum qemu_plugin_cb_flags { QEMU_PLUGIN_CB_NO_REGS, QEMU_PLUGIN_CB_R_REGS, QEMU_PLUGIN_CB_RW_REGS };
enum qemu_plugin_op { QEMU_PLUGIN_INLINE_ADD_U64 };
typedef void (*qemu_plugin_vcpu_tb_trans_cb_t)(qemu_plugin_id_t id, struct qemu_plugin_tb *tb);
typedef void (*qemu_plugin_vcpu_udata_cb_t)(unsigned int vcpu_index, void *userdata);
typedef void (*qemu_plugin_udata_cb_t)(qemu_plugin_id_t id, void *userdata);
void qemu_plugin_register_vcpu_tb_trans_cb(qemu_plugin_id_t id, qemu_plugin_vcpu_tb_trans_cb_t cb);
size_t qemu_plugin_tb_n_insns(const struct qemu_plugin_tb *tb);
struct qemu_plugin_insn *qemu_plugin_tb_get_insn(const struct qemu_plugin_tb *tb, size_t idx);
uint64_t qemu_plugin_insn_vaddr(const struct qemu_plugin_insn *insn);
void qemu_plugin_register_vcpu_tb_exec_inline(struct qemu_plugin_tb *tb, enum qemu_plugin_op op,
                                              void *ptr, uint64_t imm);
void qemu_plugin_register_vcpu_tb_exec_cb(struct qemu_plugin_tb *tb, qemu_plugin_vcpu_udata_cb_t cb,
                                          enum qemu_plugin_cb_flags flags, void *userdata);
void qemu_plugin_register_vcpu_insn_exec_cb(struct qemu_plugin_insn *insn,
                                            qemu_plugin_vcpu_udata_cb_t cb,
                                            enum qemu_plugin_cb_flags flags, void *userdata);
void qemu_plugin_register_atexit_cb(qemu_plugin_id_t id, qemu_plugin_udata_cb_t cb,
                                    void *userdata);
void qemu_plugin_outs(const char *string);
__attribute__((visibility("default"))) int qemu_plugin_version = 1;
/* --- end of the API --- */

/* One guest CPU (the Cortex-M4): plain counters suffice. */
static uint64_t executed;
static uint64_t mark_address;
static uint64_t *marks;
static size_t n_marks, capacity;

/* Every block translated, for the profile. */
struct block {
    uint64_t vaddr;
    uint64_t insns;
    uint64_t runs;
    struct block *next;
};
static struct block *blocks;
static const char *profile_path;

static void on_block(unsigned int vcpu, void *userdata)
{
    (void)vcpu;
    /* Inside a region: after an odd number of marks. */
    if (n_marks % 2 == 1) {
        ((struct block *)userdata)->runs++;
    }
}

static void on_mark(unsigned int vcpu, void *userdata)
{
    (void)vcpu;
    (void)userdata;
    if (n_marks == capacity) {
        capacity = capacity ? 2 * capacity : 64;
        marks = realloc(marks, capacity * sizeof *marks);
        if (!marks) {
            abort();
        }
    }
    marks[n_marks++] = executed;
}

static void on_translate(qemu_plugin_id_t id, struct qemu_plugin_tb *tb)
{
    (void)id;
    size_t n = qemu_plugin_tb_n_insns(tb);
    /* The whole block's count, added as it starts. */
    qemu_plugin_register_vcpu_tb_exec_inline(tb, QEMU_PLUGIN_INLINE_ADD_U64, &executed, n);
    if (profile_path && n > 0) {
        struct block *b = calloc(1, sizeof *b);
        if (!b) {
            abort();
        }
        b->vaddr = qemu_plugin_insn_vaddr(qemu_plugin_tb_get_insn(tb, 0));
        b->insns = n;
        b->next = blocks;
        blocks = b;
        qemu_plugin_register_vcpu_tb_exec_cb(tb, on_block, QEMU_PLUGIN_CB_NO_REGS, b);
    }
    for (size_t i = 0; i < n; i++) {
        struct qemu_plugin_insn *insn = qemu_plugin_tb_get_insn(tb, i);
        if (qemu_plugin_insn_vaddr(insn) == mark_address) {
            qemu_plugin_register_vcpu_insn_exec_cb(insn, on_mark, QEMU_PLUGIN_CB_NO_REGS, NULL);
        }
    }
}

static void report_at_exit(qemu_plugin_id_t id, void *userdata)
{
    (void)id;
    (void)userdata;
    char line[64];
    snprintf(line, sizeof line, "regions: marks %zu total %" PRIu64 "\n", n_marks, executed);
    qemu_plugin_outs(line);
    for (size_t i = 0; i < n_marks; i++) {
        snprintf(line, sizeof line, "regions: %" PRIu64 "\n", marks[i]);
        qemu_plugin_outs(line);
    }
    if (profile_path) {
        FILE *f = fopen(profile_path, "w");
        if (!f) {
            return;
        }
        for (struct block *b = blocks; b; b = b->next) {
            if (b->runs) {
                fprintf(f, "%" PRIx64 " %" PRIu64 " %" PRIu64 "\n", b->vaddr, b->insns, b->runs);
            }
        }
        fclose(f);
    }
}

__attribute__((visibility("default"))) int qemu_plugin_install(qemu_plugin_id_t id,
                                                              const void *info, int argc,
                                                              char **argv)
{
    (void)info;
    for (int i = 0; i < argc; i++) {
        if (strncmp(argv[i], "mark=", 5) == 0) {
            mark_address = strtoull(argv[i] + 5, NULL, 0);
        } else if (strncmp(argv[i], "profile=", 8) == 0) {
            profile_path = argv[i] + 8;
        }
    }
    if (!mark_address) {
        fprintf(stderr, "regions: no mark=ADDRESS given\n");
        return -1;
    }
    qemu_plugin_register_vcpu_tb_trans_cb(id, on_translate);
    qemu_plugin_register_atexit_cb(id, report_at_exit, NULL);
    return 0;
}
