/* The log timeline (timeline.hpp). */
#include "timeline.hpp"

#include <QHBoxLayout>

namespace viewer {

namespace {
QString mmss(int64_t us)
{
    int64_t ms = us / 1000;
    return QString("%1:%2.%3").arg(ms / 60000).arg(ms / 1000 % 60, 2, 10, QChar('0')).arg(ms / 100 % 10);
}
} // namespace

Timeline::Timeline(LogPlayer &player, const LogIndex &log, QWidget *parent)
    : QWidget(parent), player_(player), log_(log)
{
    auto *row = new QHBoxLayout(this);
    row->setContentsMargins(4, 2, 4, 2);
    auto *back = new QPushButton("◀|");
    play_ = new QPushButton("▶");
    auto *fwd = new QPushButton("|▶");
    for (auto *b : {back, play_, fwd})
        b->setFixedWidth(40);
    speed_ = new QComboBox;
    for (const char *s : {"0.1", "0.25", "0.5", "1", "2", "4", "10"})
        speed_->addItem(QString("%1x").arg(s), QString(s).toDouble());
    speed_->setCurrentIndex(3);
    slider_ = new QSlider(Qt::Horizontal);
    slider_->setRange(0, (int)std::min<int64_t>((log.end_utime() - log.start_utime()) / 1000, INT32_MAX));
    time_ = new QLabel;
    time_->setMinimumWidth(130);
    marks_ = new QComboBox;
    marks_->addItem(QString("%1 marks").arg(log.marks().size()), -1);
    for (size_t i = 0; i < log.marks().size(); i++) {
        const LogMark &m = log.marks()[i];
        marks_->addItem(mmss(m.utime - log.start_utime()) + "  " + QString::fromStdString(m.text), (int)i);
    }
    for (QWidget *w : std::initializer_list<QWidget *>{back, play_, fwd, speed_, slider_, time_, marks_})
        row->addWidget(w);
    row->setStretch(4, 1);

    auto changed = [this] {
        refresh();
        if (on_change)
            on_change();
    };
    connect(play_, &QPushButton::clicked, this, [this, changed] {
        if (player_.at_end())
            player_.seek(player_.start());
        player_.playing = !player_.playing;
        changed();
    });
    connect(back, &QPushButton::clicked, this, [this, changed] {
        player_.playing = false;
        player_.step(-1);
        changed();
    });
    connect(fwd, &QPushButton::clicked, this, [this, changed] {
        player_.playing = false;
        player_.step(+1);
        changed();
    });
    connect(speed_, &QComboBox::currentIndexChanged, this,
            [this](int) { player_.speed = speed_->currentData().toDouble(); });
    connect(slider_, &QSlider::valueChanged, this, [this, changed](int v) {
        if (updating_)
            return;
        player_.seek(player_.start() + (int64_t)v * 1000);
        changed();
    });
    connect(marks_, &QComboBox::activated, this, [this, changed](int idx) {
        int i = marks_->itemData(idx).toInt();
        if (i < 0)
            return;
        player_.playing = false;
        player_.seek(log_.marks()[i].utime);
        changed();
    });
    refresh();
}

void Timeline::refresh()
{
    updating_ = true;
    slider_->setValue((int)((player_.time() - player_.start()) / 1000));
    updating_ = false;
    play_->setText(player_.playing ? "❚❚" : "▶");
    time_->setText(mmss(player_.time() - player_.start()) + " / " + mmss(player_.end() - player_.start()));
}

} // namespace viewer
