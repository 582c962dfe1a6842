(function(){'use strict';
/* The report's players: first, previous, play/pause, next, last, a slider,
   loop | once | reflect and a speed. Keys (space plays and pauses, the
   arrows step, Home and End) act only on the player that has the focus, so
   elsewhere space still scrolls the page; several players work side by side.
   The cursor on the plot under a player follows its frame. data-frame on the
   player's root says which frame shows (the browser tests read it).
   Block comments only: the report holds no double slash outside data URIs. */
window.addEventListener('error',function(e){document.documentElement.setAttribute('data-js-error',String(e.message));});
function setup(root){
 var frames=JSON.parse(root.querySelector('script.frames').textContent);
 var xs=JSON.parse(root.querySelector('script.cursor-x').textContent);
 var img=root.querySelector('.stage img'),slider=root.querySelector('input.slider');
 var button=root.querySelector('button.play'),speed=root.querySelector('select.speed');
 var mode=root.querySelector('select.mode');
 var readout=root.querySelector('.readout'),cursor=root.querySelector('.cursor');
 var dt=parseFloat(root.getAttribute('data-dt')),interval=parseFloat(root.getAttribute('data-interval'));
 var xlo=parseFloat(root.getAttribute('data-x-lo')),xhi=parseFloat(root.getAttribute('data-x-hi'));
 var al=parseFloat(root.getAttribute('data-area-left')),aw=parseFloat(root.getAttribute('data-area-width'));
 var at=parseFloat(root.getAttribute('data-area-top')),ah=parseFloat(root.getAttribute('data-area-height'));
 var last=frames.length-1,i=0,dir=1,timer=null;
 slider.max=String(last);
 if(cursor){cursor.style.top=(100*at)+'%';cursor.style.height=(100*ah)+'%';}
 function show(k){i=Math.min(Math.max(k,0),last);img.src=frames[i];slider.value=String(i);
  var t=i*dt;readout.textContent='t = '+t.toFixed(2)+' s, frame '+(i+1)+' / '+frames.length;
  if(cursor){var f=Math.min(Math.max((xs[i]-xlo)/(xhi-xlo),0),1);cursor.style.left=(100*(al+f*aw))+'%';}
  root.setAttribute('data-frame',String(i));}
 function delay(){return interval/parseFloat(speed.value);}
 /* the next frame when playing, by the mode; -1 ends the play */
 function next(){var m=mode.value;
  if(m==='reflect'){if(last===0)return 0;if(i+dir>last||i+dir<0)dir=-dir;return i+dir;}
  if(i<last)return i+1;
  return m==='once'?-1:0;}
 function tick(){var k=next();if(k<0){pause();return;}show(k);timer=setTimeout(tick,delay());}
 function play(){if(timer===null){if(mode.value==='once'&&i===last)show(0);
  button.textContent='Pause';button.setAttribute('aria-pressed','true');timer=setTimeout(tick,delay());}}
 function pause(){if(timer!==null){clearTimeout(timer);timer=null;}button.textContent='Play';
  button.setAttribute('aria-pressed','false');}
 function step(d){pause();dir=d<0?-1:1;show(i+d);}
 function go(k){pause();show(k);}
 button.addEventListener('click',function(){if(timer===null)play();else pause();});
 root.querySelector('button.first').addEventListener('click',function(){go(0);});
 root.querySelector('button.prev').addEventListener('click',function(){step(-1);});
 root.querySelector('button.next').addEventListener('click',function(){step(1);});
 root.querySelector('button.last').addEventListener('click',function(){go(last);});
 slider.addEventListener('input',function(){pause();show(parseInt(slider.value,10));});
 root.addEventListener('keydown',function(e){
  var tag=e.target&&e.target.tagName;
  if(tag==='SELECT'||tag==='TEXTAREA'||e.altKey||e.ctrlKey||e.metaKey)return;
  if(e.target===slider&&e.key!==' ')return; /* the slider's own keys move it */
  if(e.key==='ArrowRight'){step(1);e.preventDefault();}
  else if(e.key==='ArrowLeft'){step(-1);e.preventDefault();}
  else if(e.key==='Home'){go(0);e.preventDefault();}
  else if(e.key==='End'){go(last);e.preventDefault();}
  else if(e.key===' '&&tag!=='BUTTON'){if(timer===null)play();else pause();e.preventDefault();}
 });
 root.player={show:show,play:play,pause:pause,step:step,playing:function(){return timer!==null;}};
 show(0);
 if(location.hash.indexOf('autoplay')>=0)play();
}
var players=document.querySelectorAll('.player');
for(var k=0;k<players.length;k++)setup(players[k]);
/* printing shows the folded tables too */
window.addEventListener('beforeprint',function(){var ds=document.querySelectorAll('details');
 for(var j=0;j<ds.length;j++)ds[j].open=true;});
})();
