// The picture: one output of a run on a canvas holding exactly its pixels,
// shown at 1:1 or fitted to the pane, with the mouse position in canvas
// coordinates; an animation's frames are played at their delays.

export class PictureView {
    constructor({stage, canvas, coords, player, onFrame}) {
        this.stage = stage;
        this.canvas = canvas;
        this.ctx = canvas.getContext('2d', {willReadFrequently: true});
        this.coords = coords;
        this.player = player; // {box, play, prev, next, slider, info}
        this.onFrame = onFrame || (() => {});
        this.pic = null;
        this.frame = 0;
        this.timer = null;
        this.playing = false;
        this.fit = true;
        canvas.addEventListener('mousemove', (e) => this.mouse(e));
        canvas.addEventListener('mouseleave', () => { this.coords.textContent = ''; });
        player.play.addEventListener('click', () => (this.playing ? this.pause() : this.play()));
        player.prev.addEventListener('click', () => { this.pause(); this.step(-1); });
        player.next.addEventListener('click', () => { this.pause(); this.step(1); });
        player.slider.addEventListener('input', () => {
            this.pause();
            this.draw(Number(player.slider.value));
        });
        new ResizeObserver(() => this.layout()).observe(stage);
    }

    // pic: {w, h, frames: [{rgba, delay}], loop} or null to clear.
    show(pic) {
        this.pause();
        this.pic = pic;
        this.images = pic ? pic.frames.map((f) => new ImageData(
            new Uint8ClampedArray(f.rgba), pic.w, pic.h)) : [];
        this.stage.classList.toggle('empty', !pic);
        if (!pic) {
            this.player.box.hidden = true;
            return;
        }
        this.canvas.width = pic.w;
        this.canvas.height = pic.h;
        this.plays = 0;
        const anim = pic.frames.length > 1;
        this.player.box.hidden = !anim;
        this.player.slider.max = String(pic.frames.length - 1);
        this.layout();
        this.draw(0);
        if (anim) {
            this.play();
        }
    }

    draw(k) {
        this.frame = k;
        this.ctx.putImageData(this.images[k], 0, 0);
        const n = this.images.length;
        if (n > 1) {
            this.player.slider.value = String(k);
            this.player.info.textContent =
                `frame ${k + 1}/${n} · ${this.pic.frames[k].delay} cs`;
        }
        this.onFrame(k);
    }

    // A frame's time on screen: its delay in 1/100 s; 0 plays as 1/10 s, as
    // browsers show GIFs.
    delayMs(k) {
        const d = this.pic.frames[k].delay;
        return d > 0 ? d * 10 : 100;
    }

    play() {
        if (!this.pic || this.pic.frames.length < 2) {
            return;
        }
        this.playing = true;
        this.player.play.textContent = 'Pause';
        this.player.box.classList.add('playing');
        let due = performance.now() + this.delayMs(this.frame);
        const tick = () => {
            let k = this.frame + 1;
            if (k >= this.pic.frames.length) {
                this.plays++;
                // loop -1: no loop block (play once); 0: forever; n: n more times
                const loop = this.pic.loop;
                if (loop < 0 || (loop > 0 && this.plays > loop)) {
                    this.pause();
                    return;
                }
                k = 0;
            }
            this.draw(k);
            due += this.delayMs(k);
            this.timer = setTimeout(tick, Math.max(0, due - performance.now()));
        };
        this.timer = setTimeout(tick, Math.max(0, due - performance.now()));
    }

    pause() {
        clearTimeout(this.timer);
        this.timer = null;
        this.playing = false;
        this.player.play.textContent = 'Play';
        this.player.box.classList.remove('playing');
    }

    step(d) {
        if (this.pic) {
            const n = this.pic.frames.length;
            this.draw((this.frame + d + n) % n);
        }
    }

    setFit(fit) {
        this.fit = fit;
        this.layout();
    }

    // Fitted: the whole picture in the pane, crisp pixels when enlarged.
    layout() {
        if (!this.pic) {
            return;
        }
        const {w, h} = this.pic;
        let scale = 1;
        if (this.fit) {
            const r = this.stage.getBoundingClientRect();
            scale = Math.min((r.width - 16) / w, (r.height - 16) / h);
            if (!(scale > 0)) {
                scale = 1;
            }
        }
        this.scale = scale;
        this.canvas.style.width = `${w * scale}px`;
        this.canvas.style.height = `${h * scale}px`;
        this.canvas.classList.toggle('pixelated', scale > 1);
        this.stage.classList.toggle('scroll', !this.fit);
    }

    mouse(e) {
        if (!this.pic) {
            return;
        }
        const r = this.canvas.getBoundingClientRect();
        const x = Math.floor((e.clientX - r.left) * this.pic.w / r.width);
        const y = Math.floor((e.clientY - r.top) * this.pic.h / r.height);
        if (x < 0 || y < 0 || x >= this.pic.w || y >= this.pic.h) {
            this.coords.textContent = '';
            return;
        }
        const px = this.images[this.frame].data, i = (y * this.pic.w + x) * 4;
        const hex = [px[i], px[i + 1], px[i + 2]].map((v) => v.toString(16).padStart(2, '0')).join('');
        this.coords.textContent = `x ${x}, y ${y} · #${hex}` + (px[i + 3] < 255 ? ` α ${px[i + 3]}` : '');
    }
}
