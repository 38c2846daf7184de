/* Two-buffer band transfer from a sender thread (lcd_async.h). */
#define _POSIX_C_SOURCE 200809L
#include "lcd_async.h"

#include <signal.h>
#include <string.h>

static void *sender(void *arg)
{
    lcd_async *a = arg;
    pthread_mutex_lock(&a->mu);
    for (;;) {
        while (!a->n && !a->stop)
            pthread_cond_wait(&a->cv, &a->mu);
        if (!a->n && a->stop)
            break;
        lcd_async_band b = a->q[0];          /* stays queued (in flight) while it is sent */
        int skip = a->err != 0;
        pthread_mutex_unlock(&a->mu);
        int r = skip ? 0 : lcd_panel_band(a->panel, b.y0, b.rows, b.pixels, b.stride, a->max_write);
        pthread_mutex_lock(&a->mu);
        if (r && !a->err)
            a->err = r;
        a->q[0] = a->q[1];
        a->n--;
        pthread_cond_broadcast(&a->cv);
    }
    pthread_mutex_unlock(&a->mu);
    return NULL;
}

int lcd_async_start(lcd_async *a, lcd_panel *p, size_t max_write)
{
    int r;
    memset(a, 0, sizeof *a);
    a->panel = p;
    a->max_write = max_write;
    if ((r = pthread_mutex_init(&a->mu, NULL)))
        return r;
    if ((r = pthread_cond_init(&a->cv, NULL))) {
        pthread_mutex_destroy(&a->mu);
        return r;
    }
    /* The thread blocks every signal, so SIGINT/SIGTERM reach the main
       thread (fxr-lcd stops after the frame) and never interrupt a transfer. */
    sigset_t all, old;
    sigfillset(&all);
    pthread_sigmask(SIG_SETMASK, &all, &old);
    r = pthread_create(&a->thread, NULL, sender, a);
    pthread_sigmask(SIG_SETMASK, &old, NULL);
    if (r) {
        pthread_cond_destroy(&a->cv);
        pthread_mutex_destroy(&a->mu);
        return r;
    }
    a->started = 1;
    return 0;
}

int lcd_async_submit(lcd_async *a, int y0, int rows, const void *pixels, size_t stride)
{
    pthread_mutex_lock(&a->mu);
    while (a->n == 2)
        pthread_cond_wait(&a->cv, &a->mu);
    a->q[a->n].pixels = pixels;
    a->q[a->n].y0 = y0;
    a->q[a->n].rows = rows;
    a->q[a->n].stride = stride;
    a->n++;
    a->bands++;
    int err = a->err;
    pthread_cond_broadcast(&a->cv);
    pthread_mutex_unlock(&a->mu);
    return err;
}

static int reads(const lcd_async_band *b, const void *buf)
{
    const uint8_t *p = buf;
    return p >= b->pixels && p < b->pixels + (size_t)b->rows * b->stride;
}

void lcd_async_wait(lcd_async *a, const void *buf)
{
    pthread_mutex_lock(&a->mu);
    a->waits++;
    int blocked = 0;
    for (;;) {
        int busy = 0;
        for (int i = 0; i < a->n; i++)
            busy |= reads(&a->q[i], buf);
        if (!busy)
            break;
        blocked = 1;
        pthread_cond_wait(&a->cv, &a->mu);
    }
    a->waits_blocked += (uint64_t)blocked;
    pthread_mutex_unlock(&a->mu);
}

void lcd_async_buffer_wait(void *user, const void *color) { lcd_async_wait(user, color); }

int lcd_async_drain(lcd_async *a)
{
    pthread_mutex_lock(&a->mu);
    while (a->n)
        pthread_cond_wait(&a->cv, &a->mu);
    int err = a->err;
    pthread_mutex_unlock(&a->mu);
    return err;
}

void lcd_async_stop(lcd_async *a)
{
    if (!a->started)
        return;
    pthread_mutex_lock(&a->mu);
    a->stop = 1;
    pthread_cond_broadcast(&a->cv);
    pthread_mutex_unlock(&a->mu);
    pthread_join(a->thread, NULL);
    pthread_cond_destroy(&a->cv);
    pthread_mutex_destroy(&a->mu);
    a->started = 0;
}
