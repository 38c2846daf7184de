// SPDX-License-Identifier: GPL-2.0
/*
 * fxr_spisim: a simulated SPI controller for the fxr-lcd VM test.
 *
 * Registers SPI bus 0 with one device (chip select 0) bound to the kernel's
 * own spidev driver, so user space gets a real /dev/spidev0.0 and talks to
 * it with the real SPI_IOC_MESSAGE ioctl.  Each transfer that reaches the
 * controller is appended to a log together with the values the panel's DC,
 * PROBE, RESET and BL lines had at that moment, read from a GPIO chip found
 * by label - in the test, the gpio-sim bank the port drives.  The log is
 * read back from debugfs:
 *
 *   /sys/kernel/debug/fxr_spisim/log    binary records (little-endian):
 *        u32 magic 0x46585253 ("SRXF"), u8 dc, probe, reset, bl (line
 *        values: 0 or 1, 0xff = line not found or not configured),
 *        u16 bits_per_word, u16 SPI mode bits (spi->mode), u32 speed_hz, u32 len,
 *        u64 CLOCK_MONOTONIC ns, then len bytes (the transmitted data);
 *        and, in the same order as they happened, every GPIO value the
 *        kernel sets (the gpio_value tracepoint, "set" only): u32 magic
 *        0x46585247 ("GRXF"), u32 global GPIO number, u32 value, u32 0,
 *        u64 CLOCK_MONOTONIC ns.  One buffer for both, so "PROBE rose,
 *        then these transfers, then PROBE fell" is an exact order, not a
 *        comparison of timestamps.
 *   /sys/kernel/debug/fxr_spisim/stats  one text line of counters
 *
 * When the log buffer is full further transfers are still completed but
 * only counted (dropped_bytes in stats): the test (init.sh) fails on any
 * drop rather than decoding a truncated stream.
 */
#include <linux/debugfs.h>
#include <linux/gpio/consumer.h>
#include <linux/gpio/driver.h>
#include <linux/ktime.h>
#include <linux/module.h>
#include <linux/platform_device.h>
#include <linux/slab.h>
#include <linux/spi/spi.h>
#include <linux/string.h>
#include <linux/tracepoint.h>
#include <linux/vmalloc.h>

static char *chip_label = "fxr-lcd-sim";
module_param(chip_label, charp, 0444);
MODULE_PARM_DESC(chip_label, "label of the GPIO chip holding the DC and PROBE lines");
static int dc_line;
module_param(dc_line, int, 0444);
MODULE_PARM_DESC(dc_line, "offset of the DC (data/command) line on that chip");
static int probe_line = -1;
module_param(probe_line, int, 0444);
MODULE_PARM_DESC(probe_line, "offset of the PROBE line, -1 for none");
static int reset_line = -1;
module_param(reset_line, int, 0444);
MODULE_PARM_DESC(reset_line, "offset of the RESET line, -1 for none");
static int bl_line = -1;
module_param(bl_line, int, 0444);
MODULE_PARM_DESC(bl_line, "offset of the backlight line, -1 for none");
static unsigned int log_kib = 16384;
module_param(log_kib, uint, 0444);
MODULE_PARM_DESC(log_kib, "size of the transfer log in KiB");

#define SPISIM_MAGIC 0x46585253u
#define SPISIM_GPIO_MAGIC 0x46585247u

struct spisim_gpio_rec {
	__le32 magic, gpio, value, pad;
	__le64 t_ns;
} __packed;

struct spisim_rec {
	__le32 magic;
	u8 dc, probe, reset, bl;
	__le16 bits_per_word, mode;
	__le32 speed_hz;
	__le32 len;
	__le64 t_ns;
} __packed;

static struct platform_device *spisim_pdev;
static struct spi_controller *spisim_ctlr;
static struct spi_device *spisim_spi;
static struct dentry *spisim_dir;
/* A spinlock: the tracepoint probe runs with preemption disabled. */
static DEFINE_SPINLOCK(spisim_lock);
static struct tracepoint *tp_gpio_value;
static u8 *spisim_log;
static size_t spisim_log_size, spisim_log_used;
static u64 n_transfers, n_bytes, dropped_bytes, n_dc_unknown, n_gpio_events;

static int match_label(struct gpio_chip *gc, void *data)
{
	return gc->label && strcmp(gc->label, data) == 0;
}

/* Value of line `offset` of the chip labelled chip_label, 0xff if absent.
   Looked up per transfer: the test creates the chip after loading us. */
static u8 line_value(int offset)
{
	struct gpio_chip *gc;
	struct gpio_desc *desc;
	int v;

	if (offset < 0)
		return 0xff;
	gc = gpiochip_find(chip_label, match_label);
	if (!gc || offset >= gc->ngpio)
		return 0xff;
	/* gpiochip_get_desc() is private to gpiolib; the global number is not. */
	desc = gpio_to_desc(gc->base + offset);
	if (!desc)
		return 0xff;
	/* gpio-sim sets can_sleep; transfer_one runs in process context. */
	v = gpiod_get_raw_value_cansleep(desc);
	return v < 0 ? 0xff : (u8)!!v;
}

static int spisim_transfer_one(struct spi_controller *ctlr, struct spi_device *spi,
			       struct spi_transfer *xfer)
{
	struct spisim_rec rec;
	size_t need = sizeof(rec) + xfer->len;

	if (xfer->rx_buf)
		memset(xfer->rx_buf, 0, xfer->len);   /* nothing answers on MISO */
	if (!xfer->tx_buf)
		return 0;

	rec.magic = cpu_to_le32(SPISIM_MAGIC);
	rec.dc = line_value(dc_line);
	rec.probe = line_value(probe_line);
	rec.reset = line_value(reset_line);
	rec.bl = line_value(bl_line);
	rec.mode = cpu_to_le16((u16)spi->mode);
	rec.t_ns = cpu_to_le64(ktime_get_ns());
	rec.bits_per_word = cpu_to_le16(xfer->bits_per_word);
	rec.speed_hz = cpu_to_le32(xfer->speed_hz);
	rec.len = cpu_to_le32(xfer->len);

	spin_lock_irq(&spisim_lock);
	n_transfers++;
	n_bytes += xfer->len;
	if (rec.dc == 0xff)
		n_dc_unknown++;
	if (spisim_log_used + need <= spisim_log_size) {
		memcpy(spisim_log + spisim_log_used, &rec, sizeof(rec));
		memcpy(spisim_log + spisim_log_used + sizeof(rec), xfer->tx_buf, xfer->len);
		spisim_log_used += need;
	} else {
		dropped_bytes += xfer->len;
	}
	spin_unlock_irq(&spisim_lock);
	return 0;   /* completed synchronously */
}

/* gpio_value tracepoint probe: TP_PROTO(unsigned gpio, int get, int value). */
static void spisim_gpio_probe(void *data, unsigned int gpio, int get, int value)
{
	struct spisim_gpio_rec rec;
	unsigned long flags;

	if (get)
		return;   /* our own reads of DC/PROBE, and anybody's */
	rec.magic = cpu_to_le32(SPISIM_GPIO_MAGIC);
	rec.gpio = cpu_to_le32(gpio);
	rec.value = cpu_to_le32(value);
	rec.pad = 0;
	rec.t_ns = cpu_to_le64(ktime_get_ns());
	spin_lock_irqsave(&spisim_lock, flags);
	n_gpio_events++;
	if (spisim_log_used + sizeof(rec) <= spisim_log_size) {
		memcpy(spisim_log + spisim_log_used, &rec, sizeof(rec));
		spisim_log_used += sizeof(rec);
	} else {
		dropped_bytes += sizeof(rec);
	}
	spin_unlock_irqrestore(&spisim_lock, flags);
}

static void find_tp(struct tracepoint *tp, void *priv)
{
	if (strcmp(tp->name, "gpio_value") == 0)
		tp_gpio_value = tp;
}

static ssize_t log_read(struct file *f, char __user *buf, size_t count, loff_t *ppos)
{
	size_t used;

	/* Records below `used` are complete and never change until a clear,
	   so the copy to user space (which may sleep) runs unlocked. */
	spin_lock_irq(&spisim_lock);
	used = spisim_log_used;
	spin_unlock_irq(&spisim_lock);
	return simple_read_from_buffer(buf, count, ppos, spisim_log, used);
}

/* Any write empties the log (between test phases). */
static ssize_t log_write(struct file *f, const char __user *buf, size_t count, loff_t *ppos)
{
	spin_lock_irq(&spisim_lock);
	spisim_log_used = 0;
	n_transfers = n_bytes = dropped_bytes = n_dc_unknown = n_gpio_events = 0;
	spin_unlock_irq(&spisim_lock);
	return count;
}

static const struct file_operations log_fops = {
	.owner = THIS_MODULE,
	.read = log_read,
	.write = log_write,
	.llseek = default_llseek,
};

static int stats_show(struct seq_file *s, void *unused)
{
	spin_lock_irq(&spisim_lock);
	seq_printf(s, "transfers %llu bytes %llu gpio_sets %llu logged %zu dropped_bytes %llu dc_unknown %llu\n",
		   n_transfers, n_bytes, n_gpio_events, spisim_log_used, dropped_bytes, n_dc_unknown);
	spin_unlock_irq(&spisim_lock);
	return 0;
}
DEFINE_SHOW_ATTRIBUTE(stats);

static int __init spisim_init(void)
{
	struct spi_device *spi;
	int ret;

	spisim_log_size = (size_t)log_kib * 1024;
	spisim_log = vmalloc(spisim_log_size);
	if (!spisim_log)
		return -ENOMEM;

	for_each_kernel_tracepoint(find_tp, NULL);
	if (!tp_gpio_value) {
		pr_err("fxr_spisim: no gpio_value tracepoint in this kernel\n");
		ret = -ENOENT;
		goto err_log;
	}
	ret = tracepoint_probe_register(tp_gpio_value, spisim_gpio_probe, NULL);
	if (ret)
		goto err_log;

	spisim_pdev = platform_device_register_simple("fxr-spisim", -1, NULL, 0);
	if (IS_ERR(spisim_pdev)) {
		ret = PTR_ERR(spisim_pdev);
		goto err_tp;
	}
	spisim_ctlr = spi_alloc_master(&spisim_pdev->dev, 0);
	if (!spisim_ctlr) {
		ret = -ENOMEM;
		goto err_pdev;
	}
	spisim_ctlr->bus_num = 0;
	spisim_ctlr->num_chipselect = 1;
	spisim_ctlr->mode_bits = SPI_CPOL | SPI_CPHA | SPI_CS_HIGH | SPI_LSB_FIRST | SPI_3WIRE;
	spisim_ctlr->bits_per_word_mask = SPI_BPW_MASK(8) | SPI_BPW_MASK(9) | SPI_BPW_MASK(16);
	spisim_ctlr->min_speed_hz = 1000;
	spisim_ctlr->max_speed_hz = 125000000;   /* what a Pi's SPI0 divider reaches */
	spisim_ctlr->transfer_one = spisim_transfer_one;
	ret = spi_register_controller(spisim_ctlr);
	if (ret) {
		spi_controller_put(spisim_ctlr);
		goto err_pdev;
	}

	spi = spi_alloc_device(spisim_ctlr);
	if (!spi) {
		ret = -ENOMEM;
		goto err_ctlr;
	}
	spi->chip_select = 0;
	spi->max_speed_hz = 62500000;
	spi->mode = SPI_MODE_0;
	spi->bits_per_word = 8;
	strscpy(spi->modalias, "fxr-panel", sizeof(spi->modalias));
	/* spidev's id table names no generic device: bind it explicitly. */
	spi->driver_override = kstrdup("spidev", GFP_KERNEL);
	ret = spi->driver_override ? spi_add_device(spi) : -ENOMEM;
	if (ret) {
		spi_dev_put(spi);
		goto err_ctlr;
	}
	spisim_spi = spi;

	spisim_dir = debugfs_create_dir("fxr_spisim", NULL);
	debugfs_create_file("log", 0600, spisim_dir, NULL, &log_fops);
	debugfs_create_file("stats", 0400, spisim_dir, NULL, &stats_fops);
	pr_info("fxr_spisim: spi0.0 -> spidev; %s lines DC %d RESET %d BL %d PROBE %d; log %u KiB\n",
		chip_label, dc_line, reset_line, bl_line, probe_line, log_kib);
	return 0;

err_ctlr:
	spi_unregister_controller(spisim_ctlr);
err_pdev:
	platform_device_unregister(spisim_pdev);
err_tp:
	tracepoint_probe_unregister(tp_gpio_value, spisim_gpio_probe, NULL);
	tracepoint_synchronize_unregister();
err_log:
	vfree(spisim_log);
	return ret;
}

static void __exit spisim_exit(void)
{
	debugfs_remove_recursive(spisim_dir);
	spi_unregister_device(spisim_spi);
	spi_unregister_controller(spisim_ctlr);
	platform_device_unregister(spisim_pdev);
	tracepoint_probe_unregister(tp_gpio_value, spisim_gpio_probe, NULL);
	tracepoint_synchronize_unregister();
	vfree(spisim_log);
}

module_init(spisim_init);
module_exit(spisim_exit);
MODULE_DESCRIPTION("fxr test: simulated SPI controller recording transfers with the DC line");
MODULE_LICENSE("GPL");
